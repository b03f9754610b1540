// `eyeplant step`: a command file stepped by a server in a session of its own (simulate's formats).
#include <cstdio>

#include "cli_common.hpp"
#include "commands.hpp"
#include "eyeplant/common/version.hpp"
#include "eyeplant/io/csv.hpp"
#include "eyeplant/plant/plant_config.hpp"

namespace eyeplant::cli {

namespace {
struct StepCmd {
  std::string commands, out, initial_rvec = "0,0,0", config;
  bool surrogate = false;
  client::RemoteOptions dds;
};

void run(const StepCmd& o) {
  const CommandSequence seq = read_commands_csv(o.commands, false, o.surrogate ? 3.0 : 1.0);
  const Vec3 initial = parse_vec3(o.initial_rvec, "--initial-rvec");
  const std::string plant = plant_for_request(o.config);
  wire::step_request_msg(
      {{}, 0, o.surrogate, initial, seq.u, plant});  // the wire's bounds, checked before any server is sought
  client::RemoteClient c(o.dds);
  c.wait_for_servers();
  const std::string server = c.live_servers().front();
  const wire::StepAnswer r = c.step(server, 0, o.surrogate, initial, seq.u, plant);
  Trajectory states;
  states.samples = r.states;
  write_trajectory_csv(o.out, states, seq.t0_ms, false, {}, !o.surrogate);  // the surrogate predicts no tensions
  const PlantParams params = plant_params_or_default(o.config);
  nlohmann::json made_by = provenance_json(provenance(params));
  made_by["server"] = server;
  made_by["commands"] = o.commands;
  made_by["surrogate"] = o.surrogate;
  write_provenance_beside(o.out, made_by);
  if (r.status != wire::ReplyStatus::Ok)
    throw std::runtime_error("server " + server + ": " + r.message + " (the states up to there are in '" + o.out +
                             "')");
  std::printf("stepped %zu %s step(s) on server %s (session %llu)\n", seq.u.size(),
              o.surrogate ? "surrogate (3 ms)" : "physics (1 ms)", server.c_str(),
              static_cast<unsigned long long>(r.session));
}
}  // namespace

void add_step_command(CLI::App& app) {
  auto o = std::make_shared<StepCmd>();
  auto* cmd = app.add_subcommand("step", "Step a command file on a server (physics at 1 ms, or the surrogate at 3 ms)");
  cmd->add_option("--commands", o->commands, "input CSV as for simulate (rows 1 ms apart; 3 ms apart with --surrogate)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "output CSV in simulate's format (tension and slack empty with --surrogate)")
      ->required();
  cmd->add_option("--initial-rvec", o->initial_rvec, "start at rest here (half-radians)")->capture_default_str();
  cmd->add_flag("--surrogate", o->surrogate, "step the NARX surrogate instead of the physics");
  add_dds_options(*cmd, o->dds);
  add_config_option(*cmd, o->config, "the session's plant (sent to the server); default: the server's own");
  cmd->callback([o] { run(*o); });
}

}  // namespace eyeplant::cli
