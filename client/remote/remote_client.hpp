// A client of eyeplant servers over DDS: finds servers through their status, spreads requests over all
// live ones (one partition per server), notices a server's loss (its status instance goes not-alive
// when its liveliness lease or participant lease ends) and re-sends that server's pending requests to
// another. Plans are deterministic for a request, so a repeat is harmless; duplicate replies are dropped
// by request id, and every request is answered exactly once.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "eyeplant/execution/saccade.hpp"
#include "eyeplant/wire/reader_writer.hpp"
#include "eyeplant/wire/service/convert.hpp"

namespace eyeplant::client {

struct RemoteOptions {
  dds_domainid_t domain = wire::kDefaultDomain;
  std::string dds_config;
  std::chrono::milliseconds discovery_timeout{30000};
  std::chrono::milliseconds request_timeout{600000};  // a request with no answer for this long fails the batch
};

struct RemotePlan {
  std::size_t index = 0;
  Saccade saccade;  // as a local plan_and_execute would have returned it
  std::string server_id;
};

class RemoteClient {
 public:
  explicit RemoteClient(const RemoteOptions& options);
  ~RemoteClient();
  RemoteClient(const RemoteClient&) = delete;
  RemoteClient& operator=(const RemoteClient&) = delete;

  std::uint64_t client_id() const { return client_id_; }
  const RemoteOptions& options() const { return opt_; }
  // Waits until at least `count` servers are live and reachable; throws with a sentence on timeout.
  void wait_for_servers(std::size_t count = 1);
  std::vector<std::string> live_servers() const;

  // Plans every request with at most `in_flight` outstanding; on_reply is called once per request as its
  // reply arrives (any order). `skip` lists indices already answered (a resumed batch). `plant`: a whole plant
  // configuration (JSON) every request carries, or empty for each server's own; its requests go first to the
  // servers that hold its surrogate, then to those training it.
  void plan_all(const std::vector<PlanRequest>& requests, const std::string& planner, int in_flight,
                const std::function<void(const RemotePlan&)>& on_reply, const std::set<std::size_t>& skip = {},
                const std::string& plant = {});

  // One step request, answered by one server (session ids belong to the server that opened them); `plant` names
  // a new session's plant as in plan_all; `feedback` (empty, or one per command: a plan reply's gains, see
  // feedback_points) has the server correct each command on the session's state.
  wire::StepAnswer step(const std::string& server_id, std::uint64_t session, bool surrogate, const Vec3& initial,
                        const std::vector<Vec6>& commands, const std::string& plant = {},
                        const std::vector<TrackingPoint>& feedback = {});
  // What a server last said of itself (its status), if it is known.
  std::optional<wire::ServerInfo> server_info(const std::string& server_id);

 private:
  struct Link;
  void poll_status();
  std::unique_ptr<Link> open_link(const std::string& id, dds_instance_handle_t status_writer);
  bool usable(const Link& l) const;
  // The usable server with the fewest pending requests, among those that hold `plant_hash`'s surrogate (else are
  // training it, else any); empty hash: any.
  Link* pick_server(const std::string& plant_hash = {});

  RemoteOptions opt_;
  std::uint64_t client_id_;
  std::int64_t next_sequence_ = 1;
  std::unique_ptr<wire::Participant> participant_;
  std::unique_ptr<wire::Topics> topics_;
  wire::Reader<wire::StatusMsg> status_reader_;
  wire::Entity waitset_, step_waitset_;
  std::map<std::string, std::unique_ptr<Link>> links_;
  std::vector<std::string> restarted_;  // servers seen restarting since the last look
};

}  // namespace eyeplant::client
