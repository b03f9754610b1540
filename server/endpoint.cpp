#include "endpoint.hpp"

#include <spdlog/spdlog.h>

#include <cstring>

namespace eyeplant::server {

using namespace eyeplant::wire;

namespace {
ClientKey key_of(const dds_guid_t& g) {
  ClientKey k;
  std::memcpy(k.data(), g.v, k.size());
  return k;
}
}  // namespace

Endpoint::Endpoint(const EndpointOptions& o, const std::string& server_id, std::function<void(PlanJob)> on_plan,
                   std::function<void(StepJob)> on_step)
    : opt_(o),
      id_(server_id),
      partition_(server_partition(server_id)),
      on_plan_(std::move(on_plan)),
      on_step_(std::move(on_step)),
      participant_(o.domain, o.dds_config),
      topics_(participant_.get()),
      sub_(make_subscriber(participant_.get(), partition_)),
      pub_(make_publisher(participant_.get(), partition_)) {
  Qos rpc;
  set_rpc_qos(rpc.get());
  plan_reader_ = Entity(dds_create_reader(sub_.get(), topics_.plan_request.get(), rpc.get(), nullptr), "creating the plan request reader");
  // step requests are decoded and handed on by a listener on Cyclone's receive thread: no hand-over to a reader
  // thread of our own on the way (plans take the waitset; they are long anyway)
  dds_listener_t* listener = dds_create_listener(this);
  dds_lset_data_available(listener, [](dds_entity_t, void* self) { static_cast<Endpoint*>(self)->take_steps(); });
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
  check(dds_waitset_attach(waitset_.get(), plan_cond_.get(), 0), "attaching the plan reader to the waitset");
  // a reply writer that matches a new reader wakes the loop, to send what waited for that reader
  for (const dds_entity_t w : {plan_writer_.get(), step_writer_.get()}) {
    check(dds_set_status_mask(w, DDS_PUBLICATION_MATCHED_STATUS), "watching a reply writer's matches");
    check(dds_waitset_attach(waitset_.get(), w, 1), "attaching a reply writer to the waitset");
  }
}

Endpoint::~Endpoint() { stop_listening(); }

void Endpoint::stop_listening() {
  if (step_reader_) dds_set_listener(step_reader_.get(), nullptr);  // before the members its callback uses go
  if (step_reader_) take_steps();
}

void Endpoint::poll(std::chrono::milliseconds timeout) {
  const bool waiting = waiting_replies() > 0;
  dds_attach_t triggered[4];
  check(dds_waitset_wait(waitset_.get(), triggered, 4, DDS_MSECS(waiting ? std::min<long>(10, timeout.count()) : timeout.count())),
        "waiting for requests");
  for (const dds_entity_t w : {plan_writer_.get(), step_writer_.get()}) {
    dds_publication_matched_status_t st;
    dds_get_publication_matched_status(w, &st);  // resets the trigger
  }
  take_plans();
  take_steps();  // the listener takes them as they come; this only sweeps up
  if (waiting) flush_outbox();
}

std::optional<ClientKey> Endpoint::requester_of(dds_entity_t reader, dds_instance_handle_t publication) {
  // looked up once per writer (the lookup copies the writer's QoS: too slow for every step request)
  std::lock_guard lock(writers_mutex_);
  if (const auto it = writers_.find(publication); it != writers_.end()) return it->second;
  const std::optional<dds_guid_t> g = writer_participant(reader, publication);
  if (!g) return std::nullopt;
  return writers_.emplace(publication, key_of(*g)).first->second;
}

void Endpoint::take_plans() {
  take_each<PlanRequestMsg>(plan_reader_.get(), [&](const PlanRequestMsg& m, const dds_sample_info_t& info) {
    if (info.valid_data) on_plan_({plan_call_from(m), requester_of(plan_reader_.get(), info.publication_handle)});
  });
}

void Endpoint::take_steps() {
  take_each<StepRequestMsg>(step_reader_.get(), [&](const StepRequestMsg& m, const dds_sample_info_t& info) {
    if (info.valid_data) on_step_({step_call_from(m), requester_of(step_reader_.get(), info.publication_handle)});
  });
}

bool Endpoint::reader_matched(dds_entity_t writer, const ClientKey& key) {
  std::lock_guard lock(matched_mutex_);
  if (matched_.count({writer, key})) return true;
  for (const dds_guid_t& g : matched_reader_participants(writer)) matched_.insert({writer, key_of(g)});
  return matched_.count({writer, key}) > 0;
}

void Endpoint::write(const Reply& reply) {
  const dds_return_t rc = std::visit(
      [&](const auto& r) {
        using T = std::decay_t<decltype(r)>;
        return dds_write(std::is_same_v<T, PlanReplyOut> ? plan_writer_.get() : step_writer_.get(), &r.msg);
      },
      reply);
  if (rc < 0) spdlog::error("server {}: a reply could not be written: {}", id_, dds_strretcode(rc));
}

void Endpoint::deliver(Reply reply, const std::optional<ClientKey>& requester) {
  const dds_entity_t writer = std::holds_alternative<PlanReplyOut>(reply) ? plan_writer_.get() : step_writer_.get();
  if (!requester || reader_matched(writer, *requester)) {
    write(reply);
    return;
  }
  std::lock_guard lock(outbox_mutex_);
  std::deque<Reply>& waiting = outbox_[*requester];
  if (waiting.size() >= opt_.outbox_per_client) {
    spdlog::warn("server {}: a requester whose reply reader never matched has {} replies waiting; dropping this one", id_,
                 waiting.size());
    return;
  }
  waiting.push_back(std::move(reply));
}

void Endpoint::send(PlanReplyOut reply, const std::optional<ClientKey>& requester) { deliver(std::move(reply), requester); }
void Endpoint::send(StepReplyOut reply, const std::optional<ClientKey>& requester) { deliver(std::move(reply), requester); }

void Endpoint::flush_outbox() {
  std::lock_guard lock(outbox_mutex_);
  for (auto it = outbox_.begin(); it != outbox_.end();) {
    std::deque<Reply>& waiting = it->second;
    while (!waiting.empty()) {
      const dds_entity_t writer = std::holds_alternative<PlanReplyOut>(waiting.front()) ? plan_writer_.get() : step_writer_.get();
      if (!reader_matched(writer, it->first)) break;
      write(waiting.front());
      waiting.pop_front();
    }
    it = waiting.empty() ? outbox_.erase(it) : std::next(it);
  }
}

std::size_t Endpoint::waiting_replies() const {
  std::lock_guard lock(outbox_mutex_);
  std::size_t n = 0;
  for (const auto& [key, replies] : outbox_) n += replies.size();
  return n;
}

std::vector<ClientKey> Endpoint::forget_departed() {
  std::set<dds_instance_handle_t> live;
  for (const dds_entity_t r : {plan_reader_.get(), step_reader_.get()})
    for (const dds_instance_handle_t h : matched_publications(r)) live.insert(h);
  std::set<ClientKey> before, after;
  {
    std::lock_guard lock(writers_mutex_);
    for (const auto& [h, k] : writers_) before.insert(k);
    std::erase_if(writers_, [&](const auto& w) { return live.count(w.first) == 0; });
    for (const auto& [h, k] : writers_) after.insert(k);
  }
  std::set<ClientKey> readers;
  {
    std::lock_guard lock(matched_mutex_);
    matched_.clear();
    for (const dds_entity_t w : {plan_writer_.get(), step_writer_.get()})
      for (const dds_guid_t& g : matched_reader_participants(w)) {
        matched_.insert({w, key_of(g)});
        readers.insert(key_of(g));
      }
  }
  std::vector<ClientKey> gone;
  for (const ClientKey& k : before)
    if (!after.count(k) && !readers.count(k)) gone.push_back(k);
  {
    std::lock_guard lock(outbox_mutex_);  // replies to a participant with no writer and no reader left have no one to go to
    std::erase_if(outbox_, [&](const auto& kv) { return !after.count(kv.first) && !readers.count(kv.first); });
  }
  flush_outbox();
  return gone;
}

std::size_t Endpoint::clients() const {
  std::set<ClientKey> participants;
  std::lock_guard lock(writers_mutex_);
  for (const auto& [handle, participant] : writers_) participants.insert(participant);
  return participants.size();
}

void Endpoint::publish(const ServerInfo& info) {
  status_ = status_msg(info);
  check(dds_write(status_writer_.get(), &status_), "publishing the server status");
}

void Endpoint::withdraw_status() {
  const dds_return_t rc = dds_unregister_instance(status_writer_.get(), &status_);
  if (rc < 0) spdlog::warn("server {}: withdrawing the status failed: {}", id_, dds_strretcode(rc));
}

}  // namespace eyeplant::server
