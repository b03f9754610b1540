// `eyeplant identify --out FILE.json`: an excitation played on the robot through a running bridge and recorded (or,
// with --from-recording, a recording made before), the plant fitted to it (core/identify) and written as a plant
// configuration in the format of `eyeplant config --print`, with the fit's report on standard output and the
// figure of its held-out check.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "controller/excitation_run.hpp"
#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/identify/excitation.hpp"
#include "eyeplant/identify/plant_fit.hpp"
#include "eyeplant/plant/plant_config.hpp"
#include "eyeplant/report/held_out_figure.hpp"

namespace eyeplant::cli {

namespace {
struct IdentifyCli {
  std::string config, recording, out, inertia, record, figures;
  IdentifyOptions fit;
  double min_episode_ms = 200.0;
  bool hold_shape = false;
  // the excitation played through the bridge (without --from-recording)
  double seconds = 20.0;
  ExcitationDesign design;
  int bridge_timeout_ms = 10000;
  client::RemoteOptions dds;
};

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// FILE.json -> FILE-SUFFIX: what is written beside the configuration by default.
std::string beside(const std::string& out, const std::string& suffix) {
  std::filesystem::path p(out);
  return (p.parent_path() / (p.stem().string() + suffix)).string();
}

// The excitation of `seconds` for the bridge: at its hold, a ramp to the design's first hold under the slew limit and
// a rest there, then the design (core/identify/excitation.hpp) in the bridge's motor range and under its slew limit.
std::vector<Vec6> excitation_for(const PlantModel& model, const wire::RobotStatusInfo& st, const IdentifyCli& o) {
  ExcitationDesign d = o.design;
  d.range = {st.u_min, st.u_max};
  d.max_slew = std::min(d.max_slew, 0.9 * st.max_slew);
  const double motion_ms = 1e3 * o.seconds / d.holds - 2.0 * d.rest_ms - 1.25 * d.ramp_ms;
  if (motion_ms < 300.0)
    throw std::invalid_argument("--seconds " + std::to_string(o.seconds) + " leaves each of the " +
                                std::to_string(d.holds) + " holds less than 300 ms of motion; give more seconds");
  d.motion_ms = static_cast<int>(motion_ms);
  Vec6 first;
  const std::vector<Vec6> design = identification_excitation(model, d, &first);
  const int rest = static_cast<int>(std::lround(0.3 / model.params().integrator.sample_time));
  const double step = d.max_slew * model.params().integrator.sample_time;
  const int n = std::max(rest, static_cast<int>(std::ceil((first - st.hold).cwiseAbs().maxCoeff() / step)));
  std::vector<Vec6> u(static_cast<std::size_t>(rest), st.hold);
  for (int k = 1; k <= n; ++k) u.push_back(st.hold + (first - st.hold) * (static_cast<double>(k) / n));
  u.insert(u.end(), static_cast<std::size_t>(rest), first);
  u.insert(u.end(), design.begin(), design.end());
  return u;
}

// The excitation played through the bridge and its recording written to `path`. Throws with a sentence when no bridge
// answers, or when the play stopped early (the recording so far then kept at `path`).
void record_through_bridge(const IdentifyCli& o, const PlantModel& model, const std::string& path) {
  controller::RobotStream robot(o.dds.domain, o.dds.dds_config);
  const wire::RobotStatusInfo st = robot.wait_for_bridge(std::chrono::milliseconds(o.bridge_timeout_ms));
  if (st.mode == RobotMode::Estop || st.mode == RobotMode::Fault)
    throw std::runtime_error("the bridge " + st.bridge_id + " is in " + robot_mode_name(st.mode) +
                             (st.fault.empty() ? "" : ": " + st.fault) + "; reset it first");
  if (std::abs(st.rate_hz * model.params().integrator.sample_time - 1.0) > 1e-9)
    throw std::runtime_error("the bridge runs at " + std::to_string(st.rate_hz) +
                             " Hz, not at the plant's sample rate: its recording could not be fitted");
  const std::vector<Vec6> u = excitation_for(model, st, o);
  std::printf("exciting the robot %s through bridge %s: %.1f s of motion in [%.3g, %.3g] rad, under %.0f rad/s\n",
              st.robot.c_str(), st.bridge_id.c_str(), static_cast<double>(u.size()) / st.rate_hz, st.u_min, st.u_max,
              std::min(o.design.max_slew, 0.9 * st.max_slew));
  const controller::PlayedRecording rec = controller::play_and_record(robot, st, u, [](double played, double total) {
    std::printf("  exciting: %.0f of %.0f s\n", played, total);
    std::fflush(stdout);
  });
  write_file_atomically(path, rec.csv);
  const auto after = robot.status();
  if (after && after->slew_clamps + after->range_clamps > st.slew_clamps + st.range_clamps)
    std::printf(
        "warning: the bridge clamped %llu commands of the excitation; the recording holds what was sent\n",
        static_cast<unsigned long long>(after->slew_clamps + after->range_clamps - st.slew_clamps - st.range_clamps));
  if (!rec.stopped.empty())
    throw std::runtime_error("the excitation stopped after " + std::to_string(rec.played_s) + " s: " + rec.stopped +
                             ". The recording so far (" + std::to_string(rec.rows) + " states) is kept in " + path +
                             "; fit it with `eyeplant identify --from-recording " + path + " --out FILE.json`");
  std::printf("recorded %zu states in %s\n", rec.rows, path.c_str());
}

// The held-out part measured, and simulated with the nominal and the identified plant, each at its latency.
HeldOutSeries held_out_series(const PlantIdentification& id, const IdentificationData& data, double held_out) {
  const IdentificationData check = split_held_out(data, held_out).check;
  Eigen::VectorXd nominal, identified;
  trajectory_residuals(id.nominal, check, id.nominal_latency_periods, nominal);
  trajectory_residuals(id.plant, check, id.latency_periods, identified);
  HeldOutSeries s;
  Eigen::Index k = 0;
  for (const IdentificationEpisode& e : check.episodes)
    for (std::size_t i = 1; i < e.r.size(); ++i, k += 3) {
      s.t_ms.push_back(static_cast<double>(s.t_ms.size()) * 1e3 * data.sample_time);
      s.run_start.push_back(i == 1);
      s.measured.push_back(e.r[i]);
      s.nominal.push_back(e.r[i] + nominal.segment<3>(k));
      s.identified.push_back(e.r[i] + identified.segment<3>(k));
    }
  return s;
}

void print_report(const PlantIdentification& id, const IdentificationData& data) {
  std::printf("fitted %zu runs, %.1f s of data, in %.1f s (%d simulations, %d iterations): %s\n", data.episodes.size(),
              static_cast<double>(data.periods()) * data.sample_time, id.seconds, id.evaluations, id.iterations,
              id.message.c_str());
  std::printf(
      "the inertia's scale held: I_x = %.4g kg m^2 (motion fixes only k / I and D / I: 002 eq. S5 with the\n"
      "Newton-Euler equation, scaling k, I and D together leaves every motion unchanged)\n",
      id.inertia_held(0));
  std::printf("latency: %d periods (orientation RMS at each latency tried, deg:", id.latency_periods);
  for (double v : id.latency_rms_deg) std::printf(" %.3g", v);
  std::printf(")\n%-16s %14s %14s %12s\n", "parameter", "nominal", "fitted", "std. error");
  for (const FittedParameter& p : id.parameters) {
    if (p.identified)
      std::printf("%-16s %14.6g %14.6g %12.3g\n", p.name.c_str(), p.nominal, p.fitted, p.standard_error);
    else
      std::printf("%-16s %14.6g %14s %12s  held: %s\n", p.name.c_str(), p.nominal, "(nominal)", "",
                  p.held_because.c_str());
  }
  for (int a = 0; a < 3; ++a)
    std::printf("axis %c: k / I %.6g -> %.6g N/(kg m^2), D / I %.6g -> %.6g 1/s\n", "xyz"[a],
                id.stiffness_to_inertia_nominal(a), id.stiffness_to_inertia(a), id.damping_to_inertia_nominal(a),
                id.damping_to_inertia(a));
  std::printf("correlations |rho| > 0.9:");
  int strong = 0;
  for (Eigen::Index i = 0; i < id.correlation.rows(); ++i)
    for (Eigen::Index j = i + 1; j < id.correlation.cols(); ++j)
      if (std::abs(id.correlation(i, j)) > 0.9)
        ++strong, std::printf(" %s~%s %.3f", fit_parameter_name(id.fitted[static_cast<std::size_t>(i)]),
                              fit_parameter_name(id.fitted[static_cast<std::size_t>(j)]), id.correlation(i, j));
  std::printf("%s\norientation RMS on the data fitted: nominal plant %.4g deg, identified %.4g deg\n",
              strong ? "" : " none", id.rms_nominal_deg, id.rms_deg);
  std::printf(
      "orientation RMS on the held-out end of each run (%.0f ms, not fitted): nominal plant %.4g deg, "
      "identified %.4g deg\n",
      id.held_out_ms, id.held_out_rms_nominal_deg, id.held_out_rms_deg);
}

void run(IdentifyCli& o) {
  const PlantParams nominal = plant_params_or_default(o.config);
  if (!o.inertia.empty()) o.fit.inertia = parse_vec3(o.inertia, "--inertia");
  for (int p : kInertiaShape) o.fit.hold[static_cast<std::size_t>(p)] = o.hold_shape;
  double excite_s = 0.0;
  if (o.recording.empty()) {
    const auto t0 = Clock::now();
    o.recording = o.record.empty() ? beside(o.out, "-recording.csv") : o.record;
    record_through_bridge(o, PlantModel(nominal), o.recording);
    excite_s = since(t0);
  }
  const IdentificationData data = identification_data_from_recording(o.recording, o.min_episode_ms);
  o.fit.on_latency = [&](int latency, double rms) {
    std::printf("  fitting: latency %d of 0..%d periods, residual %.4g deg\n", latency, o.fit.max_latency_periods, rms);
    std::fflush(stdout);
  };
  const PlantIdentification id = identify_plant(nominal, data, o.fit);
  print_report(id, data);
  if (id.converged) {  // before the figure, which cannot lose it
    write_file_atomically(o.out, plant_params_to_json(id.plant).dump(2) + "\n");
    std::printf("wrote the identified plant to %s (use it as --config %s)\n", o.out.c_str(), o.out.c_str());
  }
  const auto t_fig = Clock::now();
  const std::string figures = o.figures.empty() ? beside(o.out, "-figures") : o.figures;
  if (id.held_out_ms > 0.0)
    write_held_out_figure(figures, held_out_series(id, data, o.fit.held_out), id.held_out_rms_nominal_deg,
                          id.held_out_rms_deg);
  std::printf("time per stage: excitation %.1f s, fit %.1f s, figure %.1f s (%s/held_out.png)\n", excite_s, id.seconds,
              since(t_fig), figures.c_str());
  if (!id.converged) throw std::runtime_error("the fit " + id.message + "; no configuration written");
}
}  // namespace

void add_identify_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("identify",
                         "Excite the robot through the bridge, record it and fit the plant's physical parameters "
                         "to its motion (or fit a recording)");
  auto o = std::make_shared<IdentifyCli>();
  add_config_option(*cmd, o->config);
  cmd->add_option("--from-recording", o->recording,
                  "fit a recording of `eyeplant bridge --record` (or of this command) instead of exciting the robot");
  cmd->add_option("--record", o->record, "where the excitation's recording is written (default FILE-recording.csv)");
  cmd->add_option("--figures", o->figures, "the held-out check's figure (default FILE-figures/)");
  cmd->add_option("--seconds", o->seconds, "the excitation's length through the bridge, s")
      ->capture_default_str()
      ->check(CLI::Range(2.0, 600.0));
  cmd->add_option("--holds", o->design.holds, "the excitation's holds (the primary and others on a circle)")
      ->capture_default_str()
      ->check(CLI::Range(1, 50));
  cmd->add_option("--excitation-seed", o->design.seed, "seed of the excitation's motion")->capture_default_str();
  cmd->add_option("--bridge-timeout-ms", o->bridge_timeout_ms, "how long to wait for a bridge")->capture_default_str();
  add_dds_options(*cmd, o->dds);
  cmd->add_option("--out", o->out, "the identified plant configuration (JSON, as `eyeplant config --print`)")
      ->required();
  cmd->add_option("--inertia", o->inertia,
                  "IX,IY,IZ kg m^2: the globe's inertia as built; I_x is held (default: the configuration's)");
  cmd->add_flag("--hold-inertia-shape", o->hold_shape, "hold the inertia whole (default: I_y and I_z are fitted)");
  cmd->add_flag("--fit-insertions", o->fit.insertions,
                "fit each cable's head insertion too, where the data identify it (default: the configuration's)");
  cmd->add_flag("--fit-eye-insertions", o->fit.eye_insertions,
                "fit each cable's eye insertion too (on the globe; with the head insertions), where the data identify "
                "it");
  cmd->add_option("--max-latency", o->fit.max_latency_periods, "latencies searched, whole periods (default 10)")
      ->check(non_negative());
  cmd->add_option("--u-min", o->fit.range.u_min,
                  "rad: the motor range's lower bound (a command there is saturated; default 0)");
  cmd->add_option("--u-max", o->fit.range.u_max, "rad: its upper bound (default 8, the bridge's)");
  cmd->add_option("--held-out", o->fit.held_out, "the fraction of each run's end checked, not fitted (default 0.2)")
      ->check(CLI::Range(0.0, 0.9));
  cmd->add_option("--min-ms", o->fit.min_ms, "the least data accepted, ms (default 500)")->check(positive());
  cmd->add_option("--min-run-ms", o->min_episode_ms, "runs of states shorter than this are left out, ms (default 200)")
      ->check(positive());
  cmd->callback([o] { run(*o); });
}

}  // namespace eyeplant::cli
