// `eyeplant identify --from-recording REC --out FILE.json`: the plant fitted to a robot's own motion (core/identify),
// written as a plant configuration in the format of `eyeplant config --print`, with the fit's report on standard
// output.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "common/atomic_file.hpp"
#include "identify/plant_fit.hpp"
#include "plant/plant_config.hpp"

namespace eyeplant::cli {

namespace {
struct IdentifyCli {
  std::string config, recording, out, inertia;
  IdentifyOptions fit;
  double min_episode_ms = 200.0;
  bool hold_shape = false;
};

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
}  // namespace

void add_identify_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("identify", "Fit the plant's physical parameters to a robot's recorded motion");
  auto o = std::make_shared<IdentifyCli>();
  add_config_option(*cmd, o->config);
  cmd->add_option("--from-recording", o->recording, "a recording of `eyeplant bridge --record`")->required();
  cmd->add_option("--out", o->out, "the identified plant configuration (JSON, as `eyeplant config --print`)")
      ->required();
  cmd->add_option("--inertia", o->inertia,
                  "IX,IY,IZ kg m^2: the globe's inertia as built; I_x is held (default: the configuration's)");
  cmd->add_flag("--hold-inertia-shape", o->hold_shape, "hold the inertia whole (default: I_y and I_z are fitted)");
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
  cmd->callback([o] {
    const PlantParams nominal = plant_params_or_default(o->config);
    if (!o->inertia.empty()) o->fit.inertia = parse_vec3(o->inertia, "--inertia");
    for (int p : kInertiaShape) o->fit.hold[static_cast<std::size_t>(p)] = o->hold_shape;
    const IdentificationData data = identification_data_from_recording(o->recording, o->min_episode_ms);
    const PlantIdentification id = identify_plant(nominal, data, o->fit);
    print_report(id, data);
    if (!id.converged) throw std::runtime_error("the fit " + id.message + "; no configuration written");
    write_file_atomically(o->out, plant_params_to_json(id.plant).dump(2) + "\n");
    std::printf("wrote the identified plant to %s (use it as --config %s)\n", o->out.c_str(), o->out.c_str());
  });
}

}  // namespace eyeplant::cli
