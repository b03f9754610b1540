// `eyeplant status`: what the servers and the robot bridge say of themselves. It reads the two status topics
// and nothing else, so it runs under the monitor role of deploy/security/make-pki.sh.
#include <chrono>
#include <cstdio>
#include <map>
#include <thread>

#include "cli_common.hpp"
#include "commands.hpp"
#include "eyeplant/robot/safety.hpp"
#include "eyeplant/wire/reader_writer.hpp"
#include "eyeplant/wire/robot_convert.hpp"
#include "eyeplant/wire/service/convert.hpp"

namespace eyeplant::cli {

namespace {
struct StatusCmd {
  client::RemoteOptions dds;
  double wait_s = 3.0;
  bool json = false;
};

void run(const StatusCmd& o) {
  wire::Participant participant(o.dds.domain, o.dds.dds_config);
  const dds_entity_t p = participant.get();
  const wire::Topic<wire::StatusMsg> server_topic(p, wire::kStatusTopic);
  const wire::Topic<wire::RobotStatusMsg> robot_topic(p, wire::kRobotStatusTopic);
  wire::Qos sq, rq;
  wire::set_status_qos(sq.get(), 1500);
  wire::set_robot_status_qos(rq.get(), 2000);
  const wire::Reader<wire::StatusMsg> servers(p, server_topic, sq, "creating the server-status reader");
  const wire::Reader<wire::RobotStatusMsg> robots(p, robot_topic, rq, "creating the robot-status reader");
  std::this_thread::sleep_for(
      std::chrono::milliseconds(static_cast<long>(o.wait_s * 1000)));  // discovery, and the transient-local samples

  nlohmann::json out = {{"servers", nlohmann::json::array()}, {"bridges", nlohmann::json::array()}};
  std::map<std::string, nlohmann::json> by_id;
  servers.take_each([&](const wire::StatusMsg& m, const dds_sample_info_t& info) {
    if (!info.valid_data || info.instance_state != DDS_IST_ALIVE) return;
    const wire::ServerInfo s = wire::server_info_from(m);
    by_id[s.id] = {{"id", s.id},
                   {"version", s.version},
                   {"partition", s.partition},
                   {"plant_hash", s.plant_hash},
                   {"surrogate_hash", s.surrogate_hash},
                   {"capabilities", s.capabilities},
                   {"workers", s.workers},
                   {"queued", s.queued},
                   {"in_flight", s.in_flight},
                   {"served", s.served},
                   {"sessions", s.sessions},
                   {"clients", s.clients}};
  });
  for (auto& [id, j] : by_id) out["servers"].push_back(j);
  robots.take_each([&](const wire::RobotStatusMsg& m, const dds_sample_info_t& info) {
    if (!info.valid_data || info.instance_state != DDS_IST_ALIVE) return;
    const wire::RobotStatusInfo r = wire::robot_status_from(m);
    out["bridges"].push_back({{"id", r.bridge_id},
                              {"robot", r.robot},
                              {"mode", robot_mode_name(r.mode)},
                              {"fault", r.fault},
                              {"ticks", r.ticks},
                              {"commands_received", r.commands_received},
                              {"commands_missed", r.commands_missed},
                              {"commands_rejected", r.commands_rejected},
                              {"overruns", r.overruns},
                              {"frames_rejected", r.frames_rejected}});
  });
  if (o.json) {
    std::printf("%s\n", out.dump(2).c_str());
    return;
  }
  for (const auto& j : out["servers"])
    std::printf("server %s (%s): %s, %s, %d queued, %d in flight, %llu served, %s, plant %s\n",
                j["id"].get<std::string>().c_str(), j["version"].get<std::string>().c_str(),
                j["capabilities"].get<std::string>().c_str(), counted(j["workers"].get<int>(), "worker").c_str(),
                j["queued"].get<int>(), j["in_flight"].get<int>(),
                static_cast<unsigned long long>(j["served"].get<std::uint64_t>()),
                counted(j["clients"].get<unsigned>(), "client").c_str(), j["plant_hash"].get<std::string>().c_str());
  for (const auto& j : out["bridges"])
    std::printf("bridge %s on %s: %s, %s, %s (%llu missed), %s\n", j["id"].get<std::string>().c_str(),
                j["robot"].get<std::string>().c_str(), j["mode"].get<std::string>().c_str(),
                counted(j["ticks"].get<std::uint64_t>(), "period").c_str(),
                counted(j["commands_received"].get<std::uint64_t>(), "command").c_str(),
                static_cast<unsigned long long>(j["commands_missed"].get<std::uint64_t>()),
                counted(j["overruns"].get<std::uint64_t>(), "overrun").c_str());
  if (out["servers"].empty() && out["bridges"].empty()) {
    char msg[160];
    std::snprintf(msg, sizeof msg, "no server or bridge status in domain %u within %.1f s",
                  static_cast<unsigned>(o.dds.domain), o.wait_s);
    throw std::runtime_error(msg);
  }
}
}  // namespace

void add_status_command(CLI::App& app) {
  auto o = std::make_shared<StatusCmd>();
  auto* cmd = app.add_subcommand("status", "Show the live servers and robot bridges (reads the status topics only)");
  cmd->add_option("--wait-s", o->wait_s, "listen this long first")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 600.0));
  cmd->add_flag("--json", o->json, "print as JSON");
  add_dds_options(*cmd, o->dds);
  cmd->callback([o] { run(*o); });
}

}  // namespace eyeplant::cli
