#include "dispatcher.hpp"

namespace eyeplant::server {

using namespace eyeplant::wire;

PlanReplyOut answer_plan(PlannerSet& planners, const PlanJob& j, const std::string& id) {
  const PlanCall& c = j.call;
  if (!c.refusal.empty()) return plan_error_msg(c.header, ReplyStatus::InvalidRequest, c.refusal, id);
  try {
    return plan_reply_msg(c.header, planners.plan_and_execute(c.planner, c.request), id);
  } catch (const std::invalid_argument& e) {
    return plan_error_msg(c.header, ReplyStatus::InvalidRequest, e.what(), id);
  } catch (const std::exception& e) {
    return plan_error_msg(c.header, ReplyStatus::InternalError, e.what(), id);
  }
}

StepReplyOut answer_step(Sessions& sessions, const StepJob& j, const std::string& id) {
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
    StepOutcome r = sessions.step(*j.requester, j.call.session, j.call.surrogate, j.call.initial, j.call.commands);
    a.status = r.status;
    a.message = std::move(r.message);
    a.session = r.session;
    a.states = std::move(r.states);
  } catch (const std::exception& e) {
    a.status = ReplyStatus::InternalError;
    a.message = e.what();
  }
  return step_reply_msg(a);
}

namespace {
std::string refusal(ReplyStatus why) {
  return why == ReplyStatus::ShuttingDown ? "the server is shutting down; send the request to another"
                                          : "this client has as many requests queued at this server as one may; send more when some are answered";
}
}  // namespace

PlanReplyOut refuse_plan(const PlanJob& j, ReplyStatus why, const std::string& id) { return plan_error_msg(j.call.header, why, refusal(why), id); }

StepReplyOut refuse_step(const StepJob& j, ReplyStatus why, const std::string& id) {
  StepAnswer a;
  a.header = j.call.header;
  a.server_id = id;
  a.surrogate = j.call.surrogate;
  a.status = why;
  a.message = refusal(why);
  return step_reply_msg(a);
}

void submit(Jobs& jobs, Endpoint& endpoint, Job job, const std::string& id) {
  const std::optional<ClientKey> who = std::visit([](const auto& j) { return j.requester; }, job);
  if (jobs.push(who.value_or(ClientKey{}), job)) return;
  const ReplyStatus why = jobs.closed() ? ReplyStatus::ShuttingDown : ReplyStatus::OverLimit;
  std::visit(
      [&](const auto& j) {
        using T = std::decay_t<decltype(j)>;
        if constexpr (std::is_same_v<T, PlanJob>) endpoint.send(refuse_plan(j, why, id), j.requester);
        else endpoint.send(refuse_step(j, why, id), j.requester);
      },
      job);
}

Dispatcher::Dispatcher(Jobs& queue, PlannerSet& planners, Sessions& sessions, Endpoint& endpoint, std::string server_id,
                       int workers)
    : planners_(planners), sessions_(sessions), endpoint_(endpoint), id_(std::move(server_id)), queue_(queue) {
  for (int i = 0; i < std::max(1, workers); ++i) workers_.emplace_back([this] { work(); });
}

Dispatcher::~Dispatcher() { stop(); }

void Dispatcher::stop() {
  stopping_ = true;
  queue_.close();
  for (auto& t : workers_)
    if (t.joinable()) t.join();
}

void Dispatcher::work() {
  while (std::optional<Job> job = queue_.pop()) {
    ++in_flight_;
    std::visit(
        [this](const auto& j) {
          using T = std::decay_t<decltype(j)>;
          if constexpr (std::is_same_v<T, PlanJob>)
            endpoint_.send(stopping_ ? refuse_plan(j, ReplyStatus::ShuttingDown, id_) : answer_plan(planners_, j, id_), j.requester);
          else
            endpoint_.send(stopping_ ? refuse_step(j, ReplyStatus::ShuttingDown, id_) : answer_step(sessions_, j, id_), j.requester);
        },
        *job);
    --in_flight_;
    ++served_;
  }
}

}  // namespace eyeplant::server
