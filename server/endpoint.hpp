// The server's DDS side, in its partition: the request readers (plans through a waitset on the server's loop
// thread, steps by a listener on Cyclone's receive thread: neither does more than decode and hand on), the
// reply writers, and the status writer. A reply goes out as soon as its work is done if the requester's reply
// reader is matched (a reply written before would be lost: discovery is not symmetric in time); otherwise it
// waits in a bounded outbox per requester, sent when that reader matches and dropped when the requester goes.
// No worker ever waits for a client.
#pragma once

#include <chrono>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <unordered_map>
#include <variant>

#include "sessions.hpp"
#include "wire/convert.hpp"

namespace eyeplant::server {

struct PlanJob {
  wire::PlanCall call;
  std::optional<ClientKey> requester;  // the participant that wrote it (empty: unknown to DDS any more)
};
struct StepJob {
  wire::StepCall call;
  std::optional<ClientKey> requester;
};

struct EndpointOptions {
  dds_domainid_t domain = 42;
  std::string dds_config;
  int lease_ms = 1500;
  std::size_t outbox_per_client = 64;  // replies kept for a requester whose reader has not matched yet
};

class Endpoint {
 public:
  Endpoint(const EndpointOptions& options, const std::string& server_id, std::function<void(PlanJob)> on_plan,
           std::function<void(StepJob)> on_step);
  ~Endpoint();
  Endpoint(const Endpoint&) = delete;
  Endpoint& operator=(const Endpoint&) = delete;

  const std::string& partition() const { return partition_; }
  // Waits up to `timeout` for plan requests or a newly matched reply reader; hands on what came, sends what waited.
  void poll(std::chrono::milliseconds timeout);
  // Stops the step listener and hands on the step requests still in the reader (when shutting down).
  void stop_listening();

  // From any thread.
  void send(wire::PlanReplyOut reply, const std::optional<ClientKey>& requester);
  void send(wire::StepReplyOut reply, const std::optional<ClientKey>& requester);

  // Once a second: forgets the writers and readers of clients that have gone (and their waiting replies);
  // returns the participants that went, for their sessions to end.
  std::vector<ClientKey> forget_departed();
  std::size_t clients() const;
  std::size_t waiting_replies() const;

  void publish(const wire::ServerInfo& info);
  void withdraw_status();

 private:
  using Reply = std::variant<wire::PlanReplyOut, wire::StepReplyOut>;
  std::optional<ClientKey> requester_of(dds_entity_t reader, dds_instance_handle_t publication);
  void take_plans();
  void take_steps();
  bool reader_matched(dds_entity_t writer, const ClientKey& key);
  void deliver(Reply reply, const std::optional<ClientKey>& requester);
  void write(const Reply& reply);
  void flush_outbox();

  EndpointOptions opt_;
  std::string id_, partition_;
  std::function<void(PlanJob)> on_plan_;
  std::function<void(StepJob)> on_step_;
  wire::Participant participant_;
  wire::Topics topics_;
  wire::Entity sub_, pub_, plan_reader_, step_reader_, plan_writer_, step_writer_, status_writer_, waitset_, plan_cond_;
  wire::StatusMsg status_{};

  mutable std::mutex writers_mutex_;
  std::unordered_map<dds_instance_handle_t, ClientKey> writers_;  // request writer -> its participant
  mutable std::mutex matched_mutex_;
  std::set<std::pair<dds_entity_t, ClientKey>> matched_;  // reply writer x requester whose reader it matches
  mutable std::mutex outbox_mutex_;
  std::map<ClientKey, std::deque<Reply>> outbox_;
};

}  // namespace eyeplant::server
