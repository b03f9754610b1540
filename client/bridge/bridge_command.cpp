#include "bridge/bridge_command.hpp"

#include "options/cli_options.hpp"

namespace eyeplant::bridge {

using cli::non_negative;
using cli::positive;

void add_emulated_robot_options(CLI::App& cmd, EmulatedRobotOptions& e) {
  cmd.add_option("--latency-ms", e.latency_periods, "emulated robot: periods before a command reaches the motors")
      ->capture_default_str()
      ->check(CLI::Range(0, EmulatedRobotOptions::kMaxLatency));
  cmd.add_option("--noise-r", e.noise_r, "emulated robot: SD of the measured orientation (half-radians)")
      ->capture_default_str()
      ->check(non_negative());
  cmd.add_option("--noise-w", e.noise_w, "emulated robot: SD of the measured angular velocity (rad/s)")
      ->capture_default_str()
      ->check(non_negative());
  cmd.add_option("--noise-motor", e.noise_motor, "emulated robot: SD of the measured motor angles (rad)")
      ->capture_default_str()
      ->check(non_negative());
  cmd.add_option("--noise-seed", e.seed, "emulated robot: seed of the noise")->capture_default_str();
  // the robot's own plant drawn about the configuration's (core/plant/plant_perturbation.hpp)
  auto* seed = cmd.add_option_function<std::uint64_t>(
      "--robot-plant-seed",
      [&e](std::uint64_t s) {
        if (!e.plant) e.plant = PlantPerturbation{};
        e.plant->seed = s;
      },
      "emulated robot: its plant differs from the configuration's, drawn from this seed (stiffness, spindle, damping "
      "and inertia scaled by up to --robot-plant-spread, --robot-plant-rest-cables rest lengths off by up to "
      "--robot-plant-rest-mm)");
  cmd.add_option_function<double>(
         "--robot-plant-spread",
         [&e](double pct) {
           if (!e.plant) e.plant = PlantPerturbation{};
           e.plant->relative = pct / 100.0;
         },
         "emulated robot: the perturbed plant's relative spread (percent; default 3)")
      ->needs(seed)
      ->check(CLI::Range(0.0, 50.0));
  cmd.add_option_function<double>(
         "--robot-plant-rest-mm",
         [&e](double mm) {
           if (!e.plant) e.plant = PlantPerturbation{};
           e.plant->rest_length_m = mm * 1e-3;
         },
         "emulated robot: the perturbed plant's rest-length change (mm; default 1)")
      ->needs(seed)
      ->check(CLI::Range(0.0, 5.0));
  cmd.add_option_function<int>(
         "--robot-plant-rest-cables",
         [&e](int n) {
           if (!e.plant) e.plant = PlantPerturbation{};
           e.plant->rest_length_cables = n;
         },
         "emulated robot: how many cables' rest lengths the perturbed plant changes (default 2)")
      ->needs(seed)
      ->check(CLI::Range(0, kCables));
}

void add_bridge_options(CLI::App& cmd, BridgeCommand& o) {
  cmd.add_option("--robot", o.bridge.robot,
                 "emulated, or serial:DEVICE (the framing of client/bridge/serial_frame.hpp)")
      ->capture_default_str();
  cmd.add_option("--rate", o.bridge.rate_hz, "loop rate in Hz")->capture_default_str();
  cmd.add_option("--id", o.bridge.id, "bridge id in its status")->capture_default_str();
  cmd.add_option("--u-min", o.bridge.limits.u_min, "lowest motor angle (rad)")->capture_default_str();
  cmd.add_option("--u-max", o.bridge.limits.u_max, "highest motor angle (rad)")->capture_default_str();
  cmd.add_option("--max-slew", o.bridge.limits.max_slew, "fastest motor change (rad/s)")
      ->capture_default_str()
      ->check(positive());
  cmd.add_option("--hold-timeout-ms", o.bridge.limits.hold_timeout_ms, "no command this long: to the pretension hold")
      ->capture_default_str()
      ->check(CLI::Range(1, 60000));
  cmd.add_option("--link-timeout-ms", o.bridge.link_timeout_ms, "no robot state this long: a fault")
      ->capture_default_str()
      ->check(CLI::Range(1, 60000));
  cmd.add_option("--record", o.bridge.record,
                 "record every period (CSV: commands in, motor angles out, measured state, mode)");
  cmd.add_option("--seconds", o.bridge.seconds, "stop after this long (default: at SIGINT / SIGTERM)")
      ->check(non_negative());
  cmd.add_flag("--realtime", o.bridge.realtime, "ask for SCHED_FIFO and locked memory");
  cmd.add_option("--feedback-max-correction", o.bridge.feedback.max_correction,
                 "feedback: the largest correction of a motor (rad); larger ones are clipped and counted")
      ->capture_default_str()
      ->check(positive());
  cmd.add_option("--feedback-region-deg", o.bridge.feedback.region_deg,
                 "feedback: an orientation this far off the plan turns it off for the rest of the trajectory")
      ->capture_default_str()
      ->check(positive());
  cmd.add_option("--feedback-region-deg-s", o.bridge.feedback.region_deg_s,
                 "feedback: an angular velocity this far off the plan (deg/s) turns it off likewise")
      ->capture_default_str()
      ->check(positive());
  add_emulated_robot_options(cmd, o.bridge.emulated);
  cli::add_dds_options(cmd, o.bridge.domain, o.bridge.dds_config);
  cli::add_config_option(cmd, o.config);
}

void run_bridge_command(const BridgeCommand& o) {
  const PlantModel model(cli::plant_params_or_default(o.config));
  run_bridge(model, o.bridge, cli::stop_flag_on_signals());
}

}  // namespace eyeplant::bridge
