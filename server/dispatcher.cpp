#include "dispatcher.hpp"

#include <spdlog/spdlog.h>

namespace eyeplant::server {

using namespace eyeplant::wire;

PlanReplyOut answer_plan(PlannerSet& plant, const PlanJob& j, const std::string& id) {
  const PlanCall& c = j.call;
  if (!c.refusal.empty()) return plan_error_msg(c.header, ReplyStatus::InvalidRequest, c.refusal, id);
  try {
    return plan_reply_msg(c.header, plan_and_execute(plant, c.planner, c.request), id);
  } catch (const std::invalid_argument& e) {
    return plan_error_msg(c.header, ReplyStatus::InvalidRequest, e.what(), id);
  } catch (const std::exception& e) {
    return plan_error_msg(c.header, ReplyStatus::InternalError, e.what(), id);
  }
}

StepReplyOut answer_step(Sessions& sessions, const std::shared_ptr<PlannerSet>& plant, const StepJob& j,
                         const std::string& id) {
  StepAnswer a;
  a.header = j.call.header;
  a.server_id = id;
  a.surrogate = j.call.surrogate;
  if (!j.requester) {
    a.status = ReplyStatus::InvalidRequest;
    a.message = "the requesting participant is not known to DDS (any more); a session needs one";
    return step_reply_msg(a);
  }
  try {
    StepOutcome r = sessions.step(*j.requester, j.call.session, j.call.surrogate, j.call.initial, j.call.commands,
                                  plant, j.call.noise_seed, j.call.feedback);
    a.status = r.status;
    a.message = std::move(r.message);
    a.session = r.session;
    a.states = std::move(r.states);
    a.feedback_steps = static_cast<std::uint32_t>(r.feedback_steps);
    a.feedback_clips = static_cast<std::uint32_t>(r.feedback_clips);
  } catch (const std::exception& e) {
    a.status = ReplyStatus::InternalError;
    a.message = e.what();
  }
  return step_reply_msg(a);
}

PlanReplyOut refuse_plan(const PlanJob& j, ReplyStatus why, const std::string& message, const std::string& id) {
  return plan_error_msg(j.call.header, why, message, id);
}

StepReplyOut refuse_step(const StepJob& j, ReplyStatus why, const std::string& message, const std::string& id) {
  StepAnswer a;
  a.header = j.call.header;
  a.server_id = id;
  a.surrogate = j.call.surrogate;
  a.status = why;
  a.message = message;
  return step_reply_msg(a);
}

namespace {
const char* kShuttingDown = "the server is shutting down; send the request to another";

ClientKey requester(const Job& job) {
  return std::visit([](const auto& j) { return j.requester; }, job).value_or(ClientKey{});
}

template <class Fn>
void with_job(const Job& job, Fn&& fn) {
  std::visit(fn, job);
}
}  // namespace

void submit(Jobs& jobs, Endpoint& endpoint, Job job, const std::string& id) {
  if (jobs.push(requester(job), job)) return;
  const bool closed = jobs.closed();
  const ReplyStatus why = closed ? ReplyStatus::ShuttingDown : ReplyStatus::OverLimit;
  const std::string message =
      closed ? kShuttingDown
             : "this client has as many requests queued at this server as one may; send more when some are answered";
  with_job(job, [&](const auto& j) {
    using T = std::decay_t<decltype(j)>;
    if constexpr (std::is_same_v<T, PlanJob>)
      endpoint.send(refuse_plan(j, why, message, id), j.requester);
    else
      endpoint.send(refuse_step(j, why, message, id), j.requester);
  });
}

Dispatcher::Dispatcher(Jobs& queue, Plants& plants, Sessions& sessions, Endpoint& endpoint, std::string server_id,
                       int workers, std::chrono::seconds log_summary, TrainingLimits trainings)
    : plants_(plants),
      sessions_(sessions),
      endpoint_(endpoint),
      id_(std::move(server_id)),
      queue_(queue),
      log_(id_, log_summary),
      trainings_(
          trainings, [this](PlannerSet* plant, bool cancelled) { release(plant, cancelled); },
          [this](const std::string& line) { spdlog::info("server {}: {}", id_, line); }) {
  plants_.spare().lend_only_while([this] { return queue_.size() == 0; });  // a waiting request has the idle core first
  for (int i = 0; i < std::max(1, workers); ++i) workers_.emplace_back([this] { work(); });
}

Dispatcher::~Dispatcher() { stop(); }

void Dispatcher::stop() {
  stopping_ = true;
  queue_.close();
  for (auto& t : workers_)
    if (t.joinable()) t.join();
  plants_.spare().lend_only_while({});
  trainings_.stop();  // the running ones give up (cancelled by the stop flag); their requests are refused in release
  std::map<PlannerSet*, Waiting> left;
  {
    std::lock_guard lock(waiting_mutex_);
    left.swap(waiting_);
  }
  for (auto& [p, w] : left)
    for (const Job& job : w.jobs) {
      queue_.unpark(requester(job));
      reply_refused(job, ReplyStatus::ShuttingDown, kShuttingDown);
    }
}

std::size_t Dispatcher::waiting_for_surrogates() const {
  std::lock_guard lock(waiting_mutex_);
  std::size_t n = 0;
  for (const auto& [p, w] : waiting_) n += w.jobs.size();
  return n;
}

void Dispatcher::reply_refused(const Job& job, ReplyStatus why, const std::string& message) {
  with_job(job, [&](const auto& j) {
    using T = std::decay_t<decltype(j)>;
    if constexpr (std::is_same_v<T, PlanJob>)
      reply(j, refuse_plan(j, why, message, id_), Clock::now());
    else
      reply(j, refuse_step(j, why, message, id_), Clock::now());
  });
}

void Dispatcher::reply(const PlanJob& j, wire::PlanReplyOut r, Clock::time_point t0) {
  log_.record(j.call.header.client_id, j.call.header.sequence_number, "plan " + j.call.planner,
              static_cast<ReplyStatus>(r.msg.status),
              std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  endpoint_.send(std::move(r), j.requester);
}

void Dispatcher::reply(const StepJob& j, wire::StepReplyOut r, Clock::time_point t0) {
  const std::string what =
      std::string(j.call.surrogate ? "surrogate " : "physics ") + "step of " + std::to_string(j.call.commands.size()) +
      (j.call.session == 0 ? " in a new session" : " in session " + std::to_string(j.call.session));
  log_.record(j.call.header.client_id, j.call.header.sequence_number, what, static_cast<ReplyStatus>(r.msg.status),
              std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  endpoint_.send(std::move(r), j.requester);
}

void Dispatcher::work() {
  while (std::optional<Job> job = queue_.pop()) {
    struct Done {  // a heavy job's slot is freed however its handling ends
      Jobs& queue;
      const Job& job;
      ~Done() { queue.done(job); }
    } done{queue_, *job};
    const SpareThreads::Busy busy = plants_.spare().busy();  // while this worker works, its core is not lent
    ++in_flight_;
    if (stopping_)
      reply_refused(*job, ReplyStatus::ShuttingDown, kShuttingDown);
    else
      std::visit([this, t0 = Clock::now()](const auto& j) { handle(j, t0); }, *job);
    --in_flight_;
    ++served_;
  }
}

void Dispatcher::handle(const PlanJob& j, Clock::time_point t0) {
  std::shared_ptr<PlannerSet> plant = j.waited_for;
  try {
    if (!plant) plant = plants_.get(j.call.plant);
  } catch (const std::exception& e) {
    reply(j, refuse_plan(j, ReplyStatus::InvalidRequest, e.what(), id_), t0);
    return;
  }
  if (j.call.refusal.empty() && needs_surrogate(j.call.planner) && !plant->surrogate_ready()) {
    if (const std::string why = plant->surrogate_failure(); !why.empty()) {
      reply(j, refuse_plan(j, ReplyStatus::SolverFailed, "this plant's surrogate could not be made: " + why, id_), t0);
      return;
    }
    wait_for_surrogate(plant, j);
    return;
  }
  reply(j, answer_plan(*plant, j, id_), t0);
}

void Dispatcher::handle(const StepJob& j, Clock::time_point t0) {
  std::shared_ptr<PlannerSet> plant = j.waited_for;
  try {
    if (!plant) plant = plants_.get(j.call.plant);
  } catch (const std::exception& e) {
    reply(j, refuse_step(j, ReplyStatus::InvalidRequest, e.what(), id_), t0);
    return;
  }
  if (j.call.surrogate && !plant->surrogate_ready()) {
    if (const std::string why = plant->surrogate_failure(); !why.empty()) {
      reply(j, refuse_step(j, ReplyStatus::SolverFailed, "this plant's surrogate could not be made: " + why, id_), t0);
      return;
    }
    wait_for_surrogate(plant, j);
    return;
  }
  reply(j, answer_step(sessions_, plant, j, id_), t0);
}

void Dispatcher::wait_for_surrogate(const std::shared_ptr<PlannerSet>& plant, Job job) {
  bool refused = false;
  {
    std::lock_guard lock(waiting_mutex_);
    // a plant already waiting has its training queued or running; another one joins the trainings' queue
    if (!waiting_.count(plant.get()) && !trainings_.enqueue(plant))
      refused = true;
    else {
      Waiting& w = waiting_[plant.get()];
      w.plant = plant;
      std::visit([&](auto& j) { j.waited_for = plant; }, job);
      queue_.park(requester(job));
      w.jobs.push_back(std::move(job));
    }
  }
  if (refused) {
    const TrainingLimits& l = trainings_.limits();
    reply_refused(job, ReplyStatus::OverLimit,
                  "this plant has no surrogate yet and " + std::to_string(l.waiting) +
                      " plant(s) already wait for a training at this server (" + std::to_string(l.at_once) +
                      " at a time), the most it queues; send its surrogate requests later, or plan it with " +
                      "linear or physics meanwhile");
    return;
  }
  // the surrogate may have become ready (or failed) between the worker's look and the job's parking
  if (plant->surrogate_ready() || !plant->surrogate_failure().empty()) release(plant.get());
}

void Dispatcher::release(PlannerSet* plant, bool cancelled) {
  Waiting w;
  {
    std::lock_guard lock(waiting_mutex_);
    const auto it = waiting_.find(plant);
    if (it == waiting_.end()) return;
    w = std::move(it->second);
    waiting_.erase(it);
  }
  const std::string failure = w.plant->surrogate_failure();
  for (Job& job : w.jobs) {
    const ClientKey who = requester(job);
    if (cancelled || stopping_) {  // the client sends it to another server
      queue_.unpark(who);
      reply_refused(job, ReplyStatus::ShuttingDown, kShuttingDown);
    } else if (!failure.empty()) {
      queue_.unpark(who);
      reply_refused(job, ReplyStatus::SolverFailed, "this plant's surrogate could not be made: " + failure);
    } else if (!queue_.requeue(who, job)) {
      reply_refused(job, ReplyStatus::ShuttingDown, kShuttingDown);
    }
  }
}

}  // namespace eyeplant::server
