#include "eyeplant/remote/remote_client.hpp"

#include <spdlog/spdlog.h>

#include <cstdio>
#include <deque>
#include <limits>
#include <stdexcept>
#include <thread>

#include "eyeplant/plant/plant_config.hpp"

namespace eyeplant::client {

using namespace eyeplant::wire;

struct RemoteClient::Link {
  std::string id;
  bool alive = true;
  dds_instance_handle_t status_writer = 0;  // the server's incarnation: a restart under the same id changes it
  Entity publisher, subscriber;
  Writer<PlanRequestMsg> plan_writer;
  Reader<PlanReplyMsg> plan_reader;
  Writer<StepRequestMsg> step_writer;
  Reader<StepReplyMsg> step_reader;
  Entity plan_cond, step_cond;
  wire::ServerInfo info;                                      // what it last said of itself
  std::set<std::int64_t> pending;                             // request sequence numbers sent here and not answered
  std::size_t cap = std::numeric_limits<std::size_t>::max();  // the most it takes at once from this client, once it has
                                                              // said so (over_limit)
};

namespace {
std::uint64_t random_id() {
  std::random_device rd;
  return (static_cast<std::uint64_t>(rd()) << 32) ^ rd() ^
         static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
}

}  // namespace

RemoteClient::RemoteClient(const RemoteOptions& o) : opt_(o), client_id_(random_id()) {
  participant_ = std::make_unique<Participant>(o.domain, o.dds_config);
  topics_ = std::make_unique<Topics>(participant_->get());
  Qos q;
  set_status_qos(q.get(), 1500);
  status_reader_ = {participant_->get(), topics_->status, q, "creating the status reader"};
  waitset_ = Entity(dds_create_waitset(participant_->get()), "creating a waitset");
  step_waitset_ = Entity(dds_create_waitset(participant_->get()), "creating a waitset");
}

RemoteClient::~RemoteClient() = default;

void RemoteClient::poll_status() {
  status_reader_.take_each([&](const StatusMsg& m, const dds_sample_info_t& info) {
    // an invalid sample (an instance that went not-alive) still carries its key, the server id
    const std::string id = read_string(m.server_id);
    if (id.empty()) return;
    const bool alive = info.instance_state == DDS_IST_ALIVE;
    const dds_instance_handle_t writer = info.valid_data ? info.publication_handle : 0;
    auto it = links_.find(id);
    if (it == links_.end()) {
      if (alive) it = links_.emplace(id, open_link(id, writer)).first;
      if (alive && info.valid_data) it->second->info = server_info_from(m);
      return;
    }
    if (info.valid_data) it->second->info = server_info_from(m);
    if (alive && writer != 0 && it->second->status_writer != 0 && writer != it->second->status_writer) {
      // restarted under the same id: what the old incarnation owed is lost with it
      spdlog::info("server {} restarted", id);
      it->second->status_writer = writer;
      it->second->alive = false;
      restarted_.push_back(id);
    } else if (it->second->alive != alive) {
      it->second->alive = alive;
      spdlog::info("server {} {}", id, alive ? "is back" : "was lost");
    }
  });
}

std::unique_ptr<RemoteClient::Link> RemoteClient::open_link(const std::string& id,
                                                            dds_instance_handle_t status_writer) {
  auto l = std::make_unique<Link>();
  l->id = id;
  const std::string part = server_partition(id);
  l->publisher = make_publisher(participant_->get(), part);
  dds_guid_t me;
  check(dds_get_guid(participant_->get(), &me), "reading this participant's GUID");
  l->subscriber = make_subscriber(participant_->get(), reply_partition(id, me));  // the server writes our replies there
  Qos rpc;
  set_rpc_qos(rpc.get());
  l->plan_writer = {l->publisher.get(), topics_->plan_request, rpc, "creating a plan request writer"};
  l->plan_reader = {l->subscriber.get(), topics_->plan_reply, rpc, "creating a plan reply reader"};
  l->step_writer = {l->publisher.get(), topics_->step_request, rpc, "creating a step request writer"};
  l->step_reader = {l->subscriber.get(), topics_->step_reply, rpc, "creating a step reply reader"};
  l->plan_cond = Entity(dds_create_readcondition(l->plan_reader.get(), DDS_ANY_STATE), "creating a read condition");
  check(dds_waitset_attach(waitset_.get(), l->plan_cond.get(), 0), "attaching to the waitset");
  l->step_cond = Entity(dds_create_readcondition(l->step_reader.get(), DDS_ANY_STATE), "creating a read condition");
  check(dds_waitset_attach(step_waitset_.get(), l->step_cond.get(), 0), "attaching to the waitset");
  l->status_writer = status_writer;
  spdlog::debug("found server {}", id);
  return l;
}

// A server takes our requests once its readers match our writers; its reply writers for us are made at our first
// request, and it keeps our replies until they match our readers.
bool RemoteClient::usable(const Link& l) const {
  return l.alive && matched_readers(l.plan_writer.get()) > 0 && matched_readers(l.step_writer.get()) > 0;
}

std::vector<std::string> RemoteClient::live_servers() const {
  std::vector<std::string> ids;
  for (const auto& [id, l] : links_)
    if (usable(*l)) ids.push_back(id);
  return ids;
}

void RemoteClient::wait_for_servers(std::size_t count) {
  const auto until = std::chrono::steady_clock::now() + opt_.discovery_timeout;
  for (;;) {
    poll_status();
    if (live_servers().size() >= count) return;
    if (std::chrono::steady_clock::now() > until) {
      char waited[32];
      std::snprintf(waited, sizeof waited, "%g s", static_cast<double>(opt_.discovery_timeout.count()) / 1000.0);
      throw std::runtime_error("no eyeplant server answered in domain " + std::to_string(opt_.domain) + " within " +
                               waited + " (is eyeplant-server running with the same --domain and --dds-config?)");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

RemoteClient::Link* RemoteClient::pick_server(const std::string& plant_hash) {
  // 2: holds the plant's surrogate; 1: trains it; 0: neither (it would train it)
  auto rank = [&](const Link& l) {
    if (plant_hash.empty()) return 0;
    for (const wire::PlantHeld& p : l.info.plants)
      if (p.plant_hash == plant_hash) return p.surrogate >= 1.0 ? 2 : p.surrogate >= 0.0 ? 1 : 0;
    return 0;
  };
  Link* best = nullptr;
  int best_rank = -1;
  for (auto& [id, l] : links_) {
    if (!usable(*l) || l->pending.size() >= l->cap) continue;
    const int r = rank(*l);
    if (!best || r > best_rank || (r == best_rank && l->pending.size() < best->pending.size()))
      best = l.get(), best_rank = r;
  }
  return best;
}

std::optional<wire::ServerInfo> RemoteClient::server_info(const std::string& server_id) {
  poll_status();
  const auto it = links_.find(server_id);
  if (it == links_.end()) return std::nullopt;
  return it->second->info;
}

void RemoteClient::plan_all(const std::vector<PlanRequest>& requests, const std::string& planner, int in_flight,
                            const std::function<void(const RemotePlan&)>& on_reply,
                            const std::set<std::size_t>& skip_in, const std::string& plant) {
  for (const PlanRequest& r : requests)
    plan_request_msg({{}, planner, r, plant, {}});  // every bound checked before anything is sent
  // the plant is checked before anything is sent; only a surrogate's plans care where its surrogate is
  const std::string prefer = plant.empty() ? "" : plant_hash(plant_params_from_json(nlohmann::json::parse(plant)));
  const std::string route = needs_surrogate(planner) ? prefer : "";
  const std::set<std::size_t> skip = skip_in;  // a copy: the caller's set may grow as replies are recorded
  std::deque<std::size_t> waiting;
  for (std::size_t i = 0; i < requests.size(); ++i)
    if (!skip.count(i)) waiting.push_back(i);
  // sequence number -> request index; one sequence per request, kept across re-sends, so duplicates drop by id
  std::map<std::int64_t, std::size_t> seq_of_index_rev;
  std::map<std::size_t, std::int64_t> seq;
  std::set<std::size_t> answered;
  std::size_t outstanding = 0;
  auto last_progress = std::chrono::steady_clock::now();
  while (answered.size() + skip.size() < requests.size()) {
    poll_status();
    // re-queue what a lost server still owed
    for (const std::string& id : restarted_) {
      Link& l = *links_[id];
      for (std::int64_t s : l.pending) waiting.push_front(seq_of_index_rev[s]);
      if (!l.pending.empty())
        spdlog::warn("re-sending {} request(s) pending on restarted server {}", l.pending.size(), id);
      outstanding -= l.pending.size();
      l.pending.clear();
      l.alive = true;
    }
    restarted_.clear();
    for (auto& [id, l] : links_)
      if (!l->alive && !l->pending.empty()) {
        for (std::int64_t s : l->pending) waiting.push_front(seq_of_index_rev[s]);
        spdlog::warn("re-sending {} request(s) pending on lost server {}", l->pending.size(), id);
        outstanding -= l->pending.size();
        l->pending.clear();
      }
    while (!waiting.empty() && outstanding < static_cast<std::size_t>(std::max(1, in_flight))) {
      Link* l = pick_server(route);
      if (!l) break;
      const std::size_t i = waiting.front();
      waiting.pop_front();
      if (!seq.count(i)) {
        seq[i] = next_sequence_++;
        seq_of_index_rev[seq[i]] = i;
      }
      const PlanRequestOut out = plan_request_msg({{client_id_, seq[i]}, planner, requests[i], plant, {}});
      check(l->plan_writer.write(out.msg), "sending a plan request");
      l->pending.insert(seq[i]);
      ++outstanding;
    }
    dds_attach_t triggered[8];
    check(dds_waitset_wait(waitset_.get(), triggered, 8, DDS_MSECS(100)), "waiting for replies");
    for (auto& [id, l] : links_) {
      l->plan_reader.take_each([&](const PlanReplyMsg& m, const dds_sample_info_t& info) {
        if (!info.valid_data || m.header.client_id != client_id_) return;  // another client's reply in this partition
        const auto it = seq_of_index_rev.find(m.header.sequence_number);
        if (it == seq_of_index_rev.end() || answered.count(it->second)) return;  // a duplicate
        for (auto& [id2, l2] : links_)
          if (l2->pending.erase(m.header.sequence_number)) --outstanding;
        if (m.status == eyeplant_interfaces_srv_dds__STATUS_SHUTTING_DOWN) {
          // the server is going away: send nothing more there, and ask another for all it still owes
          waiting.push_front(it->second);
          l->alive = false;
          return;
        }
        if (m.status == eyeplant_interfaces_srv_dds__STATUS_OVER_LIMIT) {
          // this client has as much queued there as a client may: send it again later, and no more at once
          waiting.push_front(it->second);
          l->cap = std::max<std::size_t>(1, l->pending.size());
          return;
        }
        answered.insert(it->second);
        PlanAnswer a = plan_answer_from(m);
        on_reply({it->second, std::move(a.saccade), std::move(a.server_id)});
        last_progress = std::chrono::steady_clock::now();
      });
    }
    if (std::chrono::steady_clock::now() - last_progress > opt_.request_timeout)
      throw std::runtime_error("no reply for " + std::to_string(opt_.request_timeout.count() / 1000) + " s; " +
                               std::to_string(requests.size() - answered.size() - skip.size()) +
                               " request(s) unanswered");
    if (outstanding == 0 && !waiting.empty() && !pick_server()) {
      // every server is gone: wait for one to come (back)
      wait_for_servers(1);
      last_progress = std::chrono::steady_clock::now();
    }
  }
}

StepAnswer RemoteClient::step(const std::string& server_id, std::uint64_t session, bool surrogate, const Vec3& initial,
                              const std::vector<Vec6>& commands, const std::string& plant,
                              const std::vector<TrackingPoint>& feedback) {
  StepCall call;
  call.header = {client_id_, next_sequence_++};
  call.session = session;
  call.surrogate = surrogate;
  call.initial = initial;
  call.commands = commands;
  call.plant = plant;
  call.feedback = feedback;
  const StepRequestOut out = step_request_msg(call);
  poll_status();
  auto it = links_.find(server_id);
  if (it == links_.end() || !usable(*it->second)) throw std::runtime_error("server " + server_id + " is not reachable");
  Link& l = *it->second;
  const std::int64_t sequence = out.msg.header.sequence_number;
  check(l.step_writer.write(out.msg), "sending a step request");
  const auto sent = std::chrono::steady_clock::now(), until = sent + opt_.request_timeout;
  while (std::chrono::steady_clock::now() < until) {
    std::optional<StepAnswer> answer;
    const std::size_t n = l.step_reader.take_each([&](const StepReplyMsg& r, const dds_sample_info_t& info) {
      if (info.valid_data && r.header.client_id == client_id_ && r.header.sequence_number == sequence)
        answer = step_answer_from(r);
    });
    if (answer) return std::move(*answer);
    if (n > 0) continue;
    // a step's reply usually comes within a few hundred microseconds: look for it before sleeping on the waitset,
    // whose wake-up would add tens of microseconds to the round trip
    if (std::chrono::steady_clock::now() - sent < std::chrono::microseconds(500)) {
      std::this_thread::yield();
      continue;
    }
    dds_attach_t triggered[4];
    check(dds_waitset_wait(step_waitset_.get(), triggered, 4, DDS_MSECS(100)), "waiting for a step reply");
    poll_status();
    if (!l.alive) throw std::runtime_error("server " + server_id + " was lost during a step request");
  }
  throw std::runtime_error("server " + server_id + " did not answer a step request");
}

}  // namespace eyeplant::client
