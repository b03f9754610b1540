// `eyeplant experiment NAME`: a paradigm run in process, analysed on the physics, as numbers and figures.
#include <spdlog/spdlog.h>

#include <cstdio>

#include "cli_common.hpp"
#include "commands.hpp"
#include "experiments/experiment.hpp"
#include "experiments/preferred_torsion.hpp"
#include "experiments/stimulation.hpp"
#include <fstream>
#include "planners/planner_set.hpp"

namespace eyeplant::cli {

void print_comparison(const nlohmann::json& summary) {
  std::printf("\n%-60s %10s %10s %10s\n", "property (001 section 2.3)", "eyeplant", "seeds", "gap");
  for (const auto& r : summary["comparison"]) {
    const std::string what = r["property"], unit = r["unit"];
    if (r["seeds"].is_string())  // a property the seeds state in words
      std::printf("%-60s %10.4g %10s %10s %s\n", what.c_str(), r["ours"].get<double>(), r["seeds"].get<std::string>().c_str(), "", unit.c_str());
    else
      std::printf("%-60s %10.4g %10.4g %10.4g %s\n", what.c_str(), r["ours"].get<double>(), r["seeds"].get<double>(), r["gap"].get<double>(),
                  unit.c_str());
  }
}

namespace {
struct ExperimentCmd {
  std::string name, planner = "narx", out, surrogate, config, durations;
  unsigned seed = 1;
  CostOptions costs;
};

void run(const ExperimentCmd& o) {
  if (o.name == "list") {
    for (const auto& n : paradigm_names()) std::printf("%s\n", n.c_str());
    for (const char* n : {"stimulation-lr-mr", "stimulation-so", "half-angle", "preferred-torsion"}) std::printf("%s\n", n);
    return;
  }
  if (o.name == "preferred-torsion") {
    const std::string out = o.out.empty() ? "experiment-" + o.name : o.out;
    const PlantModel model(plant_params_or_default(o.config));
    const PretensionSolver pre(model);
    nlohmann::json summary = preferred_torsion(pre, out);
    summary["comparison"] = compare_preferred_torsion_with_seeds(summary);
    std::ofstream(std::filesystem::path(out) / "summary.json") << summary.dump(2) << "\n";
    print_comparison(summary);
    std::printf("\nresults in %s (summary.json, preferred_torsion.csv, figures/)\n", out.c_str());
    return;
  }
  if (o.name == "stimulation-lr-mr" || o.name == "stimulation-so" || o.name == "half-angle") {
    const std::string out = o.out.empty() ? "experiment-" + o.name : o.out;
    const PlantModel model(plant_params_or_default(o.config));
    const PretensionSolver pre(model);
    const nlohmann::json r = o.name == "stimulation-lr-mr" ? stimulation_lr_mr(pre, out)
                             : o.name == "stimulation-so" ? stimulation_so(pre, out)
                                                          : half_angle(pre, out);
    nlohmann::json summary = r;
    summary["comparison"] = compare_stimulation_with_seeds(r, o.name);
    std::ofstream(std::filesystem::path(out) / "summary.json") << summary.dump(2) << "\n";
    print_comparison(summary);
    std::printf("\nresults in %s (summary.json, the runs' samples as CSV, figures/)\n", out.c_str());
    return;
  }
  const Paradigm p = make_paradigm(o.name, o.seed);
  PlanRequest base;
  base.weights = cost_overrides(o.costs);
  if (!o.durations.empty()) base.durations_ms = parse_durations(o.durations);
  const std::string out = o.out.empty() ? "experiment-" + o.name : o.out;
  PlannerSet set(plant_params_or_default(o.config), o.surrogate, [](const std::string& s) { spdlog::info("{}", s); });
  const Planner& planner = set.planner(o.planner);
  spdlog::info("{}: {} saccades with the {} planner into {}", o.name, p.goals.size(), o.planner, out);
  const auto records = run_paradigm(planner, set.model(), p, out, [&](std::size_t i, const std::string& name, const Saccade* r) {
    if (!r) return;
    if (i % 10 == 0 || i + 1 == p.goals.size())
      spdlog::info("[{}/{}] {}: D {} ms, error {:.3f} deg", i + 1, p.goals.size(), name, r->plan.duration_ms, r->execution.metrics.final_error_deg);
  }, base);
  const nlohmann::json summary = write_results(out, records, o.name);
  print_comparison(summary);
  std::printf("\n%zu of %zu saccades planned and analysed; results in %s (saccades.csv, trajectories/, summary.json, figures/)\n",
              records.size(), p.goals.size(), out.c_str());
  if (records.size() < p.goals.size())
    throw std::runtime_error(std::to_string(p.goals.size() - records.size()) + " plan(s) failed; their status is in saccades.csv");
}
}  // namespace

void add_experiment_command(CLI::App& app) {
  auto o = std::make_shared<ExperimentCmd>();
  auto* cmd = app.add_subcommand("experiment", "Run a paradigm of the seeds in process and analyse it (`experiment list` names them)");
  cmd->add_option("name", o->name, "paradigm, or 'list'")->required();
  cmd->add_option("--planner", o->planner, "narx or linear")->capture_default_str();
  cmd->add_option("--out", o->out, "output directory (default experiment-NAME); an existing one is resumed");
  cmd->add_option("--seed", o->seed, "seed of the paradigm's goals")->capture_default_str();
  cmd->add_option("--surrogate", o->surrogate, "surrogate model file (default: the plant's cached one)");
  cmd->add_option("--durations", o->durations, "candidate durations in ms, e.g. 30,50,70 (default 30:20:210)");
  add_cost_options(*cmd, o->costs);
  add_config_option(*cmd, o->config);
  cmd->callback([o] { run(*o); });
}

}  // namespace eyeplant::cli
