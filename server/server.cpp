#include "server.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <unordered_map>
#include <variant>
#include <vector>

#include "job_queue.hpp"
#include "plant/plant_config.hpp"
#include "planners/planner_set.hpp"
#include "plant/plant_validation.hpp"
#include "sessions.hpp"
#include "wire/convert.hpp"

namespace eyeplant::server {

namespace {
using namespace eyeplant::wire;

struct PlanJob {
  Header header;
  std::optional<dds_guid_t> requester;
  std::string planner;
  PlanRequest request;
};

struct StepJob {
  Header header;
  std::optional<dds_guid_t> requester;
  std::uint64_t session;
  bool surrogate;
  Vec3 initial;
  std::vector<Vec6> commands;
};

using Job = std::variant<PlanJob, StepJob>;

std::string default_id() {
  char host[64] = {0};
  gethostname(host, sizeof host - 1);
  return std::string(host) + "-" + std::to_string(getpid());
}

struct StepReplyOut {
  StepReplyMsg msg{};
  std::vector<StateMsg> states;
};

class Service {
 public:
  Service(const ServerOptions& o)
      : opt_(o),
        id_(o.id.empty() ? default_id() : o.id),
        planners_(o.plant_config.empty() ? default_plant_params() : load_plant_config(o.plant_config), o.surrogate,
                  [](const std::string& s) { spdlog::info("{}", s); }),
        sessions_(planners_, std::chrono::seconds(o.session_idle_s)),
        participant_(o.domain, o.dds_config),
        topics_(participant_.get()),
        sub_(make_subscriber(participant_.get(), server_partition(id_))),
        pub_(make_publisher(participant_.get(), server_partition(id_))) {
    planners_.surrogate();  // load (or train and cache) before announcing the server
    Qos rpc;
    set_rpc_qos(rpc.get());
    plan_reader_ = Entity(dds_create_reader(sub_.get(), topics_.plan_request.get(), rpc.get(), nullptr), "creating the plan request reader");
    // step requests are decoded and enqueued by a listener on Cyclone's receive thread: no hand-over to a reader
    // thread of our own on the way (plans take the waitset below; they are long anyway)
    dds_listener_t* listener = dds_create_listener(this);
    dds_lset_data_available(listener, [](dds_entity_t, void* self) { static_cast<Service*>(self)->take_steps(); });
    const dds_entity_t step_reader = dds_create_reader(sub_.get(), topics_.step_request.get(), rpc.get(), listener);
    dds_delete_listener(listener);  // the reader keeps its own copy
    step_reader_ = Entity(step_reader, "creating the step request reader");
    plan_writer_ = Entity(dds_create_writer(pub_.get(), topics_.plan_reply.get(), rpc.get(), nullptr), "creating the plan reply writer");
    step_writer_ = Entity(dds_create_writer(pub_.get(), topics_.step_reply.get(), rpc.get(), nullptr), "creating the step reply writer");
    Qos status;
    set_status_qos(status.get(), o.lease_ms);
    status_writer_ = Entity(dds_create_writer(participant_.get(), topics_.status.get(), status.get(), nullptr), "creating the status writer");
    waitset_ = Entity(dds_create_waitset(participant_.get()), "creating a waitset");
    plan_cond_ = Entity(dds_create_readcondition(plan_reader_.get(), DDS_ANY_STATE), "creating a read condition");
    check(dds_waitset_attach(waitset_.get(), plan_cond_.get(), 0), "attaching to the waitset");
  }

  ~Service() {
    if (step_reader_) dds_set_listener(step_reader_.get(), nullptr);  // before the members its callback uses go
  }

  void run(const std::atomic<bool>& stop) {
    std::vector<std::thread> workers;
    for (int i = 0; i < std::max(1, opt_.workers); ++i) workers.emplace_back([this] { work(); });
    publish_status();
    spdlog::info("server {} ready in domain {} (partition {}), {} worker(s), plant {}, surrogate {}", id_, opt_.domain,
                 server_partition(id_), opt_.workers, plant_hash(planners_.model().params()), surrogate_hash());
    auto last_status = std::chrono::steady_clock::now();
    while (!stop) {
      dds_attach_t triggered[2];
      check(dds_waitset_wait(waitset_.get(), triggered, 2, DDS_MSECS(200)), "waiting for requests");
      take_plans();
      take_steps();  // the listener takes them as they come; this only sweeps up
      if (std::chrono::steady_clock::now() - last_status > std::chrono::seconds(1)) {
        sessions_.expire_idle();
        forget_departed();
        publish_status();
        last_status = std::chrono::steady_clock::now();
      }
    }
    spdlog::info("server {} stopping: {} queued request(s) get a shutting-down reply, work in flight finishes", id_, queue_.size());
    stopping_ = true;
    dds_set_listener(step_reader_.get(), nullptr);  // no more callbacks into what is about to go
    take_steps();
    // withdraw the status first, so that clients stop sending here while the rest is answered
    const dds_return_t rc = dds_unregister_instance(status_writer_.get(), &status_);
    if (rc < 0) spdlog::warn("server {}: withdrawing the status failed: {}", id_, dds_strretcode(rc));
    queue_.close();
    for (auto& t : workers) t.join();
    spdlog::info("server {} stopped after serving {} request(s)", id_, served_.load());
  }

 private:
  std::string surrogate_hash() {
    const NarxModel& n = planners_.surrogate();
    std::uint64_t h = 1469598103934665603ull;
    const Eigen::VectorXd w = n.weights();
    const auto* bytes = reinterpret_cast<const unsigned char*>(w.data());
    for (std::size_t i = 0; i < static_cast<std::size_t>(w.size()) * sizeof(double); ++i) h = (h ^ bytes[i]) * 1099511628211ull;
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
  }

  void publish_status() {
    copy_string(status_.server_id, id_);
    copy_string(status_.version, "0.1.0");
    copy_string(status_.partition, server_partition(id_));
    copy_string(status_.plant_hash, plant_hash(planners_.model().params()));
    if (status_.surrogate_hash[0] == '\0') copy_string(status_.surrogate_hash, surrogate_hash());
    copy_string(status_.capabilities, "plan:narx,linear step:physics,surrogate");
    status_.workers = opt_.workers;
    status_.queued = static_cast<int32_t>(queue_.size());
    status_.in_flight = in_flight_.load();
    status_.served = served_.load();
    status_.sessions = sessions_.size();
    status_.clients = static_cast<uint32_t>(known_clients());
    check(dds_write(status_writer_.get(), &status_), "publishing the server status");
  }

  template <class Msg, class Decode>
  void take_all(dds_entity_t reader, Decode&& decode) {
    void* samples[32] = {nullptr};
    dds_sample_info_t infos[32];
    for (;;) {
      const dds_return_t n = dds_take(reader, samples, infos, 32, 32);
      if (n <= 0) break;
      for (dds_return_t i = 0; i < n; ++i)
        if (infos[i].valid_data) decode(*static_cast<const Msg*>(samples[i]), requester_of(reader, infos[i].publication_handle));
      dds_return_loan(reader, samples, n);
    }
  }

  // The participant of a request's writer, looked up once per writer (the lookup copies the writer's QoS: too
  // slow for every step request).
  std::optional<dds_guid_t> requester_of(dds_entity_t reader, dds_instance_handle_t publication) {
    std::lock_guard lock(writers_mutex_);
    if (const auto it = writers_.find(publication); it != writers_.end()) return it->second;
    const std::optional<dds_guid_t> g = writer_participant(reader, publication);
    if (g) writers_.emplace(publication, *g);
    return g;
  }

  // Drops the request writers and reply readers of clients that have gone: a long-running server would
  // otherwise keep an entry for every client it ever served.
  void forget_departed() {
    std::set<dds_instance_handle_t> live;
    for (const dds_entity_t r : {plan_reader_.get(), step_reader_.get()})
      for (const dds_instance_handle_t h : matched_publications(r)) live.insert(h);
    {
      std::lock_guard lock(writers_mutex_);
      std::erase_if(writers_, [&](const auto& w) { return live.count(w.first) == 0; });
    }
    for (const dds_entity_t w : {plan_writer_.get(), step_writer_.get()}) {
      std::set<std::string> readers;
      for (const dds_guid_t& g : matched_reader_participants(w)) readers.insert(guid_key(g));
      std::lock_guard lock(requesters_mutex_);
      std::erase_if(requesters_, [&](const auto& r) { return r.first == w && readers.count(r.second) == 0; });
    }
  }

  std::size_t known_clients() {
    std::set<std::string> participants;
    std::lock_guard lock(writers_mutex_);
    for (const auto& [handle, participant] : writers_) participants.insert(guid_key(participant));
    return participants.size();
  }

  void take_plans() {
    take_all<PlanRequestMsg>(plan_reader_.get(), [&](const PlanRequestMsg& m, std::optional<dds_guid_t> who) {
      queue_.push(PlanJob{m.header, who, read_string(m.planner), plan_request_from(m)});
    });
  }

  void take_steps() {
    take_all<StepRequestMsg>(step_reader_.get(), [&](const StepRequestMsg& m, std::optional<dds_guid_t> who) {
      StepJob j{m.header, who, m.session, m.surrogate, Vec3(m.initial_rvec.x, m.initial_rvec.y, m.initial_rvec.z), {}};
      for (uint32_t i = 0; i < m.commands._length; ++i) j.commands.push_back(motor_from(m.commands._buffer[i]));
      queue_.push(std::move(j));
    });
  }

  void work() {
    while (std::optional<Job> job = queue_.pop()) {
      ++in_flight_;
      std::visit([this](auto& j) { handle(j); }, *job);
      --in_flight_;
      ++served_;
    }
  }

  void handle(PlanJob& j) {
    PlanReplyOut out;
    if (stopping_) {
      out = plan_error_msg(j.header, eyeplant_srv_dds__STATUS_SHUTTING_DOWN, "the server is shutting down; send the request to another", id_);
    } else {
      try {
        const Planner& planner = planners_.planner(j.planner);
        out = plan_reply_msg(planner.plan(j.request), j.header, id_);
      } catch (const std::invalid_argument& e) {
        out = plan_error_msg(j.header, eyeplant_srv_dds__STATUS_INVALID_REQUEST, e.what(), id_);
      } catch (const std::exception& e) {
        out = plan_error_msg(j.header, eyeplant_srv_dds__STATUS_INTERNAL_ERROR, e.what(), id_);
      }
    }
    write(plan_writer_.get(), &out.msg, j.requester);
  }

  void handle(StepJob& j) {
    StepReplyOut out;
    out.msg.header = j.header;
    copy_string(out.msg.server_id, id_);
    out.msg.surrogate = j.surrogate;
    if (stopping_) {
      out.msg.status = eyeplant_srv_dds__STATUS_SHUTTING_DOWN;
      copy_string(out.msg.message, "the server is shutting down");
    } else {
      try {
        const StepOutcome r = sessions_.step(j.header.client_id, j.session, j.surrogate, j.initial, j.commands);
        out.msg.session = r.session;
        out.msg.status = r.status == StepStatus::Ok               ? eyeplant_srv_dds__STATUS_OK
                         : r.status == StepStatus::InvalidRequest ? eyeplant_srv_dds__STATUS_INVALID_REQUEST
                         : r.status == StepStatus::UnknownSession ? eyeplant_srv_dds__STATUS_UNKNOWN_SESSION
                                                                  : eyeplant_srv_dds__STATUS_SOLVER_FAILED;
        copy_string(out.msg.message, r.message);
        for (const Sample& s : r.states) out.states.push_back(state_msg(s));
      } catch (const std::exception& e) {
        out.msg.status = eyeplant_srv_dds__STATUS_INTERNAL_ERROR;
        copy_string(out.msg.message, e.what());
      }
    }
    out.msg.states = {static_cast<uint32_t>(out.states.size()), static_cast<uint32_t>(out.states.size()),
                      out.states.empty() ? nullptr : out.states.data(), false};
    write(step_writer_.get(), &out.msg, j.requester);
  }

  // Writes a reply once the requester's reply reader is matched (a reply written before would be lost).
  void write(dds_entity_t writer, const void* msg, const std::optional<dds_guid_t>& requester) {
    if (requester && !known_requester(writer, *requester)) {
      if (wait_for_reader_of(writer, *requester, std::chrono::seconds(5))) {
        std::lock_guard lock(requesters_mutex_);
        requesters_.insert({writer, guid_key(*requester)});
      } else {
        spdlog::warn("server {}: the requester's reply reader is not matched after 5 s; writing anyway", id_);
      }
    }
    const dds_return_t rc = dds_write(writer, msg);
    if (rc < 0) spdlog::error("server {}: a reply could not be written: {}", id_, dds_strretcode(rc));
  }

  static std::string guid_key(const dds_guid_t& g) { return std::string(reinterpret_cast<const char*>(g.v), sizeof g.v); }
  // Requesters whose reply reader this writer has already matched (checked once per client).
  bool known_requester(dds_entity_t writer, const dds_guid_t& g) {
    std::lock_guard lock(requesters_mutex_);
    return requesters_.count({writer, guid_key(g)}) > 0;
  }

  ServerOptions opt_;
  std::string id_;
  std::mutex requesters_mutex_;
  std::set<std::pair<dds_entity_t, std::string>> requesters_;
  std::mutex writers_mutex_;
  std::unordered_map<dds_instance_handle_t, dds_guid_t> writers_;  // request writer -> its participant
  PlannerSet planners_;
  Sessions sessions_;
  Participant participant_;
  Topics topics_;
  Entity sub_, pub_, plan_reader_, step_reader_, plan_writer_, step_writer_, status_writer_, waitset_, plan_cond_;
  JobQueue<Job> queue_;
  StatusMsg status_{};
  std::atomic<int> in_flight_{0};
  std::atomic<std::uint64_t> served_{0};
  std::atomic<bool> stopping_{false};
};
}  // namespace

void run_server(const ServerOptions& options, const std::atomic<bool>& stop) {
  Service s(options);
  s.run(stop);
}

}  // namespace eyeplant::server
