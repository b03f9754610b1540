// The server's DDS side. Requests come in the server's partition (plans through a waitset on the server's loop
// thread, steps by a listener on Cyclone's receive thread: neither does more than decode and hand on). Replies
// go to each client through reply writers of its own, in a partition named by the client's participant GUID
// (wire::reply_partition), created at its first reply: a client that stops reading fills only its own writers'
// history and holds back no other client. A reply is written as soon as its work is done if the client's reply
// reader is matched and its writer has room (writes never block: a full history returns at once); otherwise it
// waits in a bounded outbox of that client, written when the reader matches or room comes, and dropped when the
// client goes. No worker ever waits for a client.
// With `ros2`, the same request and reply topics are also served in the default partition as rmw_cyclonedds uses
// them, so that ROS 2 service clients are answered: their requests come through readers of their own, their replies
// go out through one plan and one step reply writer that every ROS 2 client reads (taking its own by the header's
// client id), and the status also goes out as ROS 2's unkeyed message (wire/topics.hpp: set_ros_service_qos).
#pragma once

#include <chrono>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <unordered_map>
#include <variant>

#include "eyeplant/wire/reader_writer.hpp"
#include "eyeplant/wire/service/convert.hpp"
#include "sessions.hpp"

namespace eyeplant::server {

struct PlanJob {
  wire::PlanCall call;
  std::optional<ClientKey> requester;  // the participant that wrote it (empty: unknown to DDS any more)
  // The plant it waited aside for (its surrogate): answered on that one when it comes back, even if the plant
  // cache let it go meanwhile (looking it up again would make a new one to wait for, round the cache for ever).
  std::shared_ptr<PlannerSet> waited_for;
};
struct StepJob {
  wire::StepCall call;
  std::optional<ClientKey> requester;
  std::shared_ptr<PlannerSet> waited_for;
};

struct EndpointOptions {
  dds_domainid_t domain = 42;
  std::string dds_config;
  int lease_ms = 1500;
  std::size_t outbox_per_client = 256;  // replies kept for a client whose reader has not matched, or has no room
  bool ros2 = false;                    // also serve ROS 2's service clients in the default partition
};

class Endpoint {
 public:
  Endpoint(const EndpointOptions& options, const std::string& server_id, std::function<void(PlanJob)> on_plan,
           std::function<void(StepJob)> on_step);
  ~Endpoint();
  Endpoint(const Endpoint&) = delete;
  Endpoint& operator=(const Endpoint&) = delete;

  const std::string& partition() const { return partition_; }
  // Waits up to `timeout` for plan requests or a newly matched reply reader; hands on what came, writes what waited.
  void poll(std::chrono::milliseconds timeout);
  // Stops the step listener and hands on the step requests still in the reader (when shutting down).
  void stop_listening();

  // From any thread. A reply without a known requester has no channel to go to and is dropped (logged).
  void send(wire::PlanReplyOut reply, const std::optional<ClientKey>& requester);
  void send(wire::StepReplyOut reply, const std::optional<ClientKey>& requester);

  // Once a second: forgets the clients that have gone (their request writers, reply channels and waiting
  // replies); returns them, for their sessions and queued requests to go too.
  std::vector<ClientKey> forget_departed();
  std::size_t clients() const;
  std::size_t waiting_replies() const;

  void publish(const wire::ServerInfo& info);
  void withdraw_status();

 private:
  using Reply = std::variant<wire::PlanReplyOut, wire::StepReplyOut>;
  // One client's reply writers, in its own partition (a ROS 2 client's are the shared ones), and what waits to be
  // written to it.
  struct Channel {
    std::mutex m;
    ClientKey key;
    bool shared = false;
    wire::Entity publisher;
    wire::Writer<wire::PlanReplyMsg> own_plan_writer;
    wire::Writer<wire::StepReplyMsg> own_step_writer;
    const wire::Writer<wire::PlanReplyMsg>* plan_writer = nullptr;  // own_*, or the shared ROS 2 ones
    const wire::Writer<wire::StepReplyMsg>* step_writer = nullptr;
    std::deque<Reply> outbox;
    // replies dropped since the last warning: one line per client per second at most, with the count (issue 35)
    std::size_t dropped = 0;
    std::chrono::steady_clock::time_point warned{};
    bool reading(dds_entity_t writer) const;  // the client's reply reader is matched
    dds_return_t write(const wire::PlanReplyOut& r) const { return plan_writer->write(r.msg); }
    dds_return_t write(const wire::StepReplyOut& r) const { return step_writer->write(r.msg); }
  };
  std::optional<ClientKey> requester_of(dds_entity_t reader, dds_instance_handle_t publication, bool ros);
  void take_plans();
  void take_steps();
  std::shared_ptr<Channel> channel(const ClientKey& key);  // made at the client's first reply
  void open_ros2();
  void deliver(Reply reply, const std::optional<ClientKey>& requester);
  // Writes the channel's waiting replies in order while its reader is matched and its writers have room (c.m held).
  void drain(Channel& c);
  void flush_outboxes();
  // Counts a dropped reply of the channel (c.m held), and warns if its last warning is a second old.
  void count_dropped(Channel& c);

  EndpointOptions opt_;
  std::string id_, partition_;
  std::function<void(PlanJob)> on_plan_;
  std::function<void(StepJob)> on_step_;
  wire::Participant participant_;
  wire::Topics topics_;
  wire::Entity sub_;
  wire::Reader<wire::PlanRequestMsg> plan_reader_;
  wire::Reader<wire::StepRequestMsg> step_reader_;
  wire::Writer<wire::StatusMsg> status_writer_;
  wire::Entity waitset_, plan_cond_;
  wire::StatusOut status_;
  // --ros2: the default partition's readers, shared reply writers and the ROS 2 status
  wire::Entity ros_sub_, ros_pub_;
  wire::Topic<wire::RosStatusMsg> ros_status_topic_;
  wire::Reader<wire::PlanRequestMsg> ros_plan_reader_;
  wire::Reader<wire::StepRequestMsg> ros_step_reader_;
  wire::Writer<wire::PlanReplyMsg> ros_plan_writer_;
  wire::Writer<wire::StepReplyMsg> ros_step_writer_;
  wire::Writer<wire::RosStatusMsg> ros_status_writer_;
  wire::Entity ros_plan_cond_;
  wire::RosStatusOut ros_status_;

  mutable std::mutex writers_mutex_;
  std::unordered_map<dds_instance_handle_t, ClientKey> writers_;  // request writer -> its participant
  std::set<ClientKey> ros_clients_;                               // those that came through the ROS 2 readers
  mutable std::mutex channels_mutex_;                             // the map; each channel has its own lock
  std::map<ClientKey, std::shared_ptr<Channel>> channels_;
};

}  // namespace eyeplant::server
