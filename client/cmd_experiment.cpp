// `eyeplant experiment NAME`: a paradigm or experiment of the seeds run in this process, analysed on the physics,
// as numbers and figures (core/experiments/experiment_run: the same code as `eyeplant batch` and `eyeplant sweep`).
#include <spdlog/spdlog.h>

#include <cstdio>
#include <thread>

#include "cli_common.hpp"
#include "commands.hpp"
#include "common/printed.hpp"
#include "experiments/experiment_run.hpp"
#include "planners/planner_set.hpp"

namespace eyeplant::cli {

void print_comparison(const nlohmann::json& summary) {
  std::printf("\n%-60s %10s %10s %10s %-6s %s\n", "property", "eyeplant", "seeds", "gap", "unit", "seeds' source");
  for (const auto& r : summary["comparison"]) {
    const std::string what = r["property"], unit = r["unit"], source = r.value("source", "");
    const double ours = printed(r["ours"].get<double>(), 6);
    if (r["seeds"].is_string())  // a property the seeds state in words
      std::printf("%-60s %10.4g %10s %10s %-6s %s\n", what.c_str(), ours, r["seeds"].get<std::string>().c_str(), "", unit.c_str(), source.c_str());
    else
      std::printf("%-60s %10.4g %10.4g %10.4g %-6s %s\n", what.c_str(), ours, r["seeds"].get<double>(), printed(r["gap"].get<double>(), 6),
                  unit.c_str(), source.c_str());
  }
}

namespace {
struct ExperimentCmd {
  std::string name, planner = default_planner_name(), out, surrogate, config;
  unsigned seed = 1;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  PlanOptions plan;
};

void run(const ExperimentCmd& o) {
  if (o.name == "list") {
    for (const auto& n : experiment_names()) std::printf("%s\n", n.c_str());
    return;
  }
  check_experiment_name(o.name);
  ExperimentSetup s;
  s.name = o.name;
  s.seed = o.seed;
  s.out = o.out.empty() ? "experiment-" + o.name : o.out;
  s.base = plan_base(o.plan);
  s.plant = plant_params_or_default(o.config);
  if (!plans_saccades(o.name)) {  // no plans: the pretension and the physics of this process
    const PlantModel model(s.plant);
    s.provenance = provenance(s.plant, "", "", o.seed, s.base);
    print_comparison(run_experiment(s, nullptr, local_physics(model)));
    std::printf("\nresults in %s (summary.json, the runs' samples as CSV, figures/)\n", s.out.c_str());
    return;
  }
  PlannerSet set(s.plant, o.surrogate, [](const std::string& m) { spdlog::info("{}", m); });
  const Planner& planner = set.planner(o.planner);
  s.provenance = provenance(s.plant, o.planner, needs_surrogate(o.planner) ? surrogate_hash(set.surrogate()) : "", o.seed, s.base);
  LocalSaccades saccades(planner, set.model(), o.threads);
  spdlog::info("{}: the {} planner into {} on {} thread(s)", o.name, o.planner, s.out.string(), o.threads);
  std::size_t done = 0;
  const nlohmann::json summary = run_experiment(s, &saccades, local_physics(set.model()), [&](std::size_t, const std::string& name, const Saccade* r, const std::string&) {
    ++done;
    if (r && done % 10 == 0) spdlog::info("[{}] {}: D {} ms, error {:.3f} deg", done, name, r->plan.duration_ms, r->execution.metrics.final_error_deg);
  });
  print_comparison(summary);
  if (!is_paradigm(o.name)) {
    std::printf("\nresults in %s (summary.json, its CSV, figures/)\n", s.out.c_str());
    return;
  }
  const std::size_t planned = summary["planned"], analysed = summary["saccades"];
  std::printf("\n%zu of %zu saccades planned and analysed; results in %s (saccades.csv, trajectories/, summary.json, figures/)\n", analysed,
              planned, s.out.c_str());
  if (analysed < planned) throw std::runtime_error(std::to_string(planned - analysed) + " plan(s) failed; their status is in saccades.csv");
}
}  // namespace

void add_experiment_command(CLI::App& app) {
  auto o = std::make_shared<ExperimentCmd>();
  auto* cmd = app.add_subcommand("experiment", "Run a paradigm or experiment of the seeds in process and analyse it (`experiment list` names them)");
  cmd->add_option("name", o->name, "experiment, or 'list'")->required();
  cmd->add_option("--planner", o->planner, planner_help())->capture_default_str();
  cmd->add_option("--out", o->out, "output directory (default experiment-NAME); an existing one is resumed");
  cmd->add_option("--seed", o->seed, "seed of the paradigm's goals")->capture_default_str();
  cmd->add_option("--surrogate", o->surrogate, "surrogate model file (default: the plant's cached one)");
  cmd->add_option("--threads", o->threads, "saccades planned at once (the results do not depend on it)")->capture_default_str()->check(CLI::Range(1, 64));
  add_plan_options(*cmd, o->plan);
  add_config_option(*cmd, o->config);
  cmd->callback([o] { run(*o); });
}

}  // namespace eyeplant::cli
