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

dds_guid_t guid_of(const ClientKey& k) {
  dds_guid_t g;
  std::memcpy(g.v, k.data(), k.size());
  return g;
}

std::string hex_of(const dds_guid_t& g) {
  static const char* hex = "0123456789abcdef";
  std::string s;
  for (unsigned char b : g.v) s += hex[b >> 4], s += hex[b & 15];
  return s;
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
      sub_(make_subscriber(participant_.get(), partition_)) {
  Qos rpc;
  set_rpc_qos(rpc.get());
  plan_reader_ = {sub_.get(), topics_.plan_request, rpc, "creating the plan request reader"};
  // step requests are decoded and handed on by a listener on Cyclone's receive thread: no hand-over to a reader
  // thread of our own on the way (plans take the waitset; they are long anyway)
  dds_listener_t* listener = dds_create_listener(this);
  dds_lset_data_available(listener, [](dds_entity_t, void* self) { static_cast<Endpoint*>(self)->take_steps(); });
  step_reader_ = {sub_.get(), topics_.step_request, rpc, "creating the step request reader", listener};
  dds_delete_listener(listener);  // the reader keeps its own copy
  Qos status;
  set_status_qos(status.get(), o.lease_ms);
  status_writer_ = {participant_.get(), topics_.status, status, "creating the status writer"};
  waitset_ = Entity(dds_create_waitset(participant_.get()), "creating a waitset");
  plan_cond_ = Entity(dds_create_readcondition(plan_reader_.get(), DDS_ANY_STATE), "creating a read condition");
  check(dds_waitset_attach(waitset_.get(), plan_cond_.get(), 0), "attaching the plan reader to the waitset");
  if (o.ros2) open_ros2();
}

void Endpoint::open_ros2() {
  const dds_entity_t p = participant_.get();
  dds_guid_t guid;
  check(dds_get_guid(p, &guid), "reading the participant's GUID");
  Qos readers, writers;
  set_ros_service_qos(readers.get(), hex_of(guid), false);
  set_ros_service_qos(writers.get(), hex_of(guid), true);
  ros_sub_ = make_subscriber(p, "");
  ros_pub_ = make_publisher(p, "");
  ros_plan_reader_ = {ros_sub_.get(), topics_.plan_request, readers, "creating the ROS 2 plan request reader"};
  dds_listener_t* listener = dds_create_listener(this);
  dds_lset_data_available(listener, [](dds_entity_t, void* self) { static_cast<Endpoint*>(self)->take_steps(); });
  ros_step_reader_ = {ros_sub_.get(), topics_.step_request, readers, "creating the ROS 2 step request reader",
                      listener};
  dds_delete_listener(listener);
  ros_plan_writer_ = {ros_pub_.get(), topics_.plan_reply, writers, "creating the ROS 2 plan reply writer"};
  ros_step_writer_ = {ros_pub_.get(), topics_.step_reply, writers, "creating the ROS 2 step reply writer"};
  ros_plan_cond_ = Entity(dds_create_readcondition(ros_plan_reader_.get(), DDS_ANY_STATE), "creating a read condition");
  check(dds_waitset_attach(waitset_.get(), ros_plan_cond_.get(), 0), "attaching the ROS 2 plan reader to the waitset");
  for (const dds_entity_t w : {ros_plan_writer_.get(), ros_step_writer_.get()}) {
    check(dds_set_status_mask(w, DDS_PUBLICATION_MATCHED_STATUS), "watching a reply writer's matches");
    check(dds_waitset_attach(waitset_.get(), w, 1), "attaching a reply writer to the waitset");
  }
  ros_status_topic_ = {p, kRosStatusTopic};
  Qos status;
  set_status_qos(status.get(), opt_.lease_ms);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(status.get(), 1, &xcdr1);
  ros_status_writer_ = {ros_pub_.get(), ros_status_topic_, status, "creating the ROS 2 status writer"};
}

Endpoint::~Endpoint() { stop_listening(); }

void Endpoint::stop_listening() {
  if (!step_reader_) return;
  for (const dds_entity_t r : {step_reader_.get(), ros_step_reader_.get()})
    if (r > 0) dds_set_listener(r, nullptr);  // before the members its callback uses go
  take_steps();
}

void Endpoint::poll(std::chrono::milliseconds timeout) {
  const bool waiting = waiting_replies() > 0;
  dds_attach_t triggered[8];
  check(dds_waitset_wait(waitset_.get(), triggered, 8,
                         DDS_MSECS(waiting ? std::min<long>(5, timeout.count()) : timeout.count())),
        "waiting for requests");
  take_plans();
  take_steps();  // the listener takes them as they come; this only sweeps up
  flush_outboxes();
}

std::optional<ClientKey> Endpoint::requester_of(dds_entity_t reader, dds_instance_handle_t publication, bool ros) {
  // looked up once per writer (the lookup copies the writer's QoS: too slow for every step request)
  std::lock_guard lock(writers_mutex_);
  if (const auto it = writers_.find(publication); it != writers_.end()) return it->second;
  const std::optional<dds_guid_t> g = writer_participant(reader, publication);
  if (!g) return std::nullopt;
  if (ros) ros_clients_.insert(key_of(*g));
  return writers_.emplace(publication, key_of(*g)).first->second;
}

void Endpoint::take_plans() {
  for (const auto& [reader, ros] : {std::pair{&plan_reader_, false}, std::pair{&ros_plan_reader_, true}}) {
    if (!*reader) continue;
    reader->take_each([&](const PlanRequestMsg& m, const dds_sample_info_t& info) {
      if (info.valid_data)
        on_plan_({plan_call_from(m), requester_of(reader->get(), info.publication_handle, ros), nullptr});
    });
  }
}

void Endpoint::take_steps() {
  for (const auto& [reader, ros] : {std::pair{&step_reader_, false}, std::pair{&ros_step_reader_, true}}) {
    if (!*reader) continue;
    reader->take_each([&](const StepRequestMsg& m, const dds_sample_info_t& info) {
      if (info.valid_data)
        on_step_({step_call_from(m), requester_of(reader->get(), info.publication_handle, ros), nullptr});
    });
  }
}

bool Endpoint::Channel::reading(dds_entity_t writer) const {
  if (!shared) return matched_readers(writer) > 0;
  const dds_guid_t me = guid_of(key);
  for (const dds_guid_t& g : matched_reader_participants(writer))
    if (std::memcmp(g.v, me.v, sizeof me.v) == 0) return true;
  return false;
}

std::shared_ptr<Endpoint::Channel> Endpoint::channel(const ClientKey& key) {
  const bool ros = [&] {
    std::lock_guard lock(writers_mutex_);
    return ros_clients_.count(key) > 0;
  }();
  std::lock_guard lock(channels_mutex_);
  std::shared_ptr<Channel>& c = channels_[key];
  if (c) return c;
  c = std::make_shared<Channel>();
  c->key = key;
  if (ros) {  // the shared writers, watched from the start
    c->shared = true;
    c->plan_writer = &ros_plan_writer_;
    c->step_writer = &ros_step_writer_;
    return c;
  }
  c->publisher = make_publisher(participant_.get(), reply_partition(id_, guid_of(key)));
  Qos reply;
  set_reply_qos(reply.get());
  c->own_plan_writer = {c->publisher.get(), topics_.plan_reply, reply, "creating a plan reply writer"};
  c->own_step_writer = {c->publisher.get(), topics_.step_reply, reply, "creating a step reply writer"};
  c->plan_writer = &c->own_plan_writer;
  c->step_writer = &c->own_step_writer;
  // the loop wakes when the client's reader matches, to write what waited for it
  for (const dds_entity_t w : {c->plan_writer->get(), c->step_writer->get()}) {
    check(dds_set_status_mask(w, DDS_PUBLICATION_MATCHED_STATUS), "watching a reply writer's matches");
    check(dds_waitset_attach(waitset_.get(), w, 1), "attaching a reply writer to the waitset");
  }
  return c;
}

void Endpoint::drain(Channel& c) {
  while (!c.outbox.empty()) {
    const Reply& r = c.outbox.front();
    const dds_entity_t w = std::holds_alternative<PlanReplyOut>(r) ? c.plan_writer->get() : c.step_writer->get();
    if (!c.reading(w)) return;  // discovery is not symmetric in time: a reply written now would be lost
    const dds_return_t rc = std::visit([&](const auto& x) { return c.write(x); }, r);
    if (rc == DDS_RETCODE_TIMEOUT) return;  // the client has not taken what it was sent: no room yet
    if (rc < 0) spdlog::error("server {}: a reply could not be written: {}", id_, dds_strretcode(rc));
    c.outbox.pop_front();
  }
}

void Endpoint::deliver(Reply reply, const std::optional<ClientKey>& requester) {
  if (!requester) {
    spdlog::warn("server {}: a request came from a participant DDS no longer knows; its reply has nowhere to go", id_);
    return;
  }
  const std::shared_ptr<Channel> c = channel(*requester);
  std::lock_guard lock(c->m);
  if (c->outbox.size() >= opt_.outbox_per_client) {
    count_dropped(*c);
    return;
  }
  c->outbox.push_back(std::move(reply));
  drain(*c);
}

void Endpoint::count_dropped(Channel& c) {
  ++c.dropped;
  const auto now = std::chrono::steady_clock::now();
  if (now - c.warned < std::chrono::seconds(1)) return;
  spdlog::warn("server {}: client {} does not take its replies ({} waiting): dropped {} repl{} since the last warning",
               id_, hex_of(guid_of(c.key)), c.outbox.size(), c.dropped, c.dropped == 1 ? "y" : "ies");
  c.dropped = 0;
  c.warned = now;
}

void Endpoint::send(PlanReplyOut reply, const std::optional<ClientKey>& requester) {
  deliver(std::move(reply), requester);
}
void Endpoint::send(StepReplyOut reply, const std::optional<ClientKey>& requester) {
  deliver(std::move(reply), requester);
}

void Endpoint::flush_outboxes() {
  std::vector<std::shared_ptr<Channel>> all;
  {
    std::lock_guard lock(channels_mutex_);
    for (const auto& [key, c] : channels_) all.push_back(c);
  }
  for (const auto& c : all) {
    std::lock_guard lock(c->m);
    for (const dds_entity_t w : {c->plan_writer->get(), c->step_writer->get()}) {
      dds_publication_matched_status_t st;
      dds_get_publication_matched_status(w, &st);  // resets the waitset's trigger
    }
    drain(*c);
  }
}

std::size_t Endpoint::waiting_replies() const {
  std::lock_guard lock(channels_mutex_);
  std::size_t n = 0;
  for (const auto& [key, c] : channels_) {
    std::lock_guard busy(c->m);
    n += c->outbox.size();
  }
  return n;
}

std::vector<ClientKey> Endpoint::forget_departed() {
  std::set<dds_instance_handle_t> live;
  for (const dds_entity_t r : {plan_reader_.get(), step_reader_.get(), ros_plan_reader_.get(), ros_step_reader_.get()})
    if (r > 0)
      for (const dds_instance_handle_t h : matched_publications(r)) live.insert(h);
  std::set<ClientKey> still;
  {
    std::lock_guard lock(writers_mutex_);
    std::erase_if(writers_, [&](const auto& w) { return live.count(w.first) == 0; });
    for (const auto& [h, k] : writers_) still.insert(k);
  }
  std::vector<ClientKey> gone;
  std::lock_guard lock(channels_mutex_);
  for (auto it = channels_.begin(); it != channels_.end();) {
    // a client with no request writer left and no reply reader matched has gone; its channel goes with it
    const Channel& c = *it->second;
    if (still.count(it->first) || c.reading(c.plan_writer->get()) || c.reading(c.step_writer->get())) {
      ++it;
      continue;
    }
    gone.push_back(it->first);
    if (std::lock_guard busy(it->second->m); c.dropped > 0)
      spdlog::warn("server {}: client {} has gone; {} more of its replies were dropped", id_, hex_of(guid_of(c.key)),
                   c.dropped);
    if (!c.shared)
      for (const dds_entity_t w : {c.plan_writer->get(), c.step_writer->get()}) dds_waitset_detach(waitset_.get(), w);
    it = channels_.erase(it);
  }
  std::lock_guard forget(writers_mutex_);
  for (const ClientKey& k : gone) ros_clients_.erase(k);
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
  check(status_writer_.write(status_.msg), "publishing the server status");
  if (!ros_status_writer_) return;
  ros_status_ = ros_status_msg(info);
  check(ros_status_writer_.write(ros_status_.msg), "publishing the ROS 2 server status");
}

void Endpoint::withdraw_status() {
  const dds_return_t rc = dds_unregister_instance(status_writer_.get(), &status_.msg);
  if (rc < 0) spdlog::warn("server {}: withdrawing the status failed: {}", id_, dds_strretcode(rc));
  if (ros_status_writer_) dds_unregister_instance(ros_status_writer_.get(), &ros_status_.msg);
}

}  // namespace eyeplant::server
