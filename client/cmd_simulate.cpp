// `eyeplant simulate`: drive the physics plant with a command file and write the trajectory.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <stdexcept>

#include "cli_common.hpp"
#include "commands.hpp"
#include "eyeplant/common/printed.hpp"
#include "eyeplant/common/version.hpp"
#include "eyeplant/io/csv.hpp"
#include "eyeplant/plant/plant_config.hpp"
#include "eyeplant/sim/motor_noise.hpp"
#include "eyeplant/sim/simulation.hpp"

namespace eyeplant::cli {

namespace {
struct SimulateOptions {
  std::string commands, out, config, initial_rvec = "0,0,0";
  std::uint64_t seed = 1;
};

void print_summary(const Trajectory& traj) {
  const Sample& a = traj.samples.front();
  const Sample& b = traj.samples.back();
  double peak = 0.0;
  for (const Sample& s : traj.samples) peak = std::max(peak, s.omega.norm() * kDegPerRad);
  std::printf("simulated %.0f ms: the eye went from azimuth %.2f, elevation %.2f, torsion %.2f deg\n", b.t_ms - a.t_ms,
              printed(azimuth_deg(a.r), 2), printed(elevation_deg(a.r), 2), printed(torsion_deg(a.r), 2));
  std::printf("                 to azimuth %.2f, elevation %.2f, torsion %.2f deg (r = [%.5f, %.5f, %.5f] half-rad)\n",
              printed(azimuth_deg(b.r), 2), printed(elevation_deg(b.r), 2), printed(torsion_deg(b.r), 2),
              printed(b.r.x(), 5), printed(b.r.y(), 5), printed(b.r.z(), 5));
  std::printf("peak angular speed %.1f deg/s; final speed %.3f deg/s; a cable slack in %d of %zu samples\n", peak,
              b.omega.norm() * kDegPerRad, traj.slack_samples, traj.samples.size());
}

void run(const SimulateOptions& o) {
  const PlantParams params = plant_params_or_default(o.config);
  const PlantModel model(params);
  const Vec3 r0 = parse_vec3(o.initial_rvec, "--initial-rvec");
  const CommandSequence seq = read_commands_csv(o.commands, model.has_head(), 1e3 * params.integrator.sample_time);
  auto integrator = make_integrator(model);
  const bool long_run = seq.u.size() >= 100000;
  // a plant with motor noise: the commands as its motors deliver them, around the first row's (the resting command)
  const std::vector<Vec6> delivered = seq.u.empty() ? seq.u
                                                    : noisy_commands(seq.u, seq.u.front(), params.motor_noise,
                                                                     1e3 * params.integrator.sample_time, o.seed);
  const Trajectory traj =
      simulate(*integrator, PlantState::at_rest(r0), delivered, seq.tau_head, [&](std::size_t done, std::size_t total) {
        if (long_run)
          spdlog::info("simulated {} of {} samples ({:.0f} %)", done, total,
                       100.0 * static_cast<double>(done) / static_cast<double>(total));
      });
  write_trajectory_csv(o.out, traj, seq.t0_ms, model.has_head(),
                       params.motor_noise.on() ? std::span<const Vec6>(delivered) : std::span<const Vec6>());
  nlohmann::json made_by = provenance_json(provenance(params, o.seed));
  made_by["commands"] = o.commands;
  made_by["initial_rvec"] = {r0.x(), r0.y(), r0.z()};
  write_provenance_beside(o.out, made_by);
  if (!traj.ok())
    throw std::runtime_error(traj.message + "; the " + std::to_string(traj.samples.size()) +
                             " samples up to there are in '" + o.out + "'");
  print_summary(traj);
}
}  // namespace

void add_simulate_command(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  auto* cmd = app.add_subcommand(
      "simulate", "Drive the physics plant with a command file (one row per ms) and write the trajectory");
  cmd->add_option("--commands", o->commands,
                  "input CSV: t_ms,u_IR,u_MR,u_SR,u_LR,u_IO,u_SO (+ tau_hx,tau_hy,tau_hz with the head), rad and N m")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out,
                  "output CSV: t_ms,r_x..r_z (half-rad),w_x..w_z (rad/s, head frame),T_IR..T_SO (N),slack")
      ->required();
  cmd->add_option("--initial-rvec", o->initial_rvec, "start at rest at this rotation vector rx,ry,rz (half-radians)")
      ->capture_default_str();
  cmd->add_option(
         "--seed", o->seed,
         "the draw of the plant's motor noise (when its configuration has any); the delivered commands are written too")
      ->capture_default_str();
  add_config_option(*cmd, o->config);
  cmd->callback([o] { run(*o); });
}

}  // namespace eyeplant::cli
