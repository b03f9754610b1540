// `eyeplant experiment NAME`: a paradigm or experiment of the seeds run in this process, analysed on the physics,
// as numbers and figures (core/experiments/experiment_run: the same code as `eyeplant batch` and `eyeplant sweep`).
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "cli_common.hpp"
#include "commands.hpp"
#include "eyeplant/common/printed.hpp"
#include "eyeplant/experiments/experiment_run.hpp"
#include "eyeplant/planners/planner_set.hpp"

namespace eyeplant::cli {

void print_comparison(const std::vector<SeedComparison>& rows) {
  std::printf("\n%-60s %10s %10s %10s %-6s %s\n", "property", "eyeplant", "seeds", "gap", "unit", "seeds' source");
  for (const SeedComparison& r : rows) {
    const double ours = printed(r.ours, 6);
    if (!r.seeds)  // a property the seeds state in words
      std::printf("%-60s %10.4g %10s %10s %-6s %s\n", r.property.c_str(), ours, r.seeds_worded.c_str(), "",
                  r.unit.c_str(), r.source.c_str());
    else
      std::printf("%-60s %10.4g %10.4g %10.4g %-6s %s\n", r.property.c_str(), ours, *r.seeds,
                  printed(r.ours - *r.seeds, 6), r.unit.c_str(), r.source.c_str());
  }
}

namespace {
// What `experiment list` says of each: what it is, how many saccades or runs, and roughly how long it takes on 2 cores
// with the default narx planner and a cached surrogate (the paradigms: docs/experiments.md's figures, horizontal-
// continuous scaled from continuous per saccade; the others measured 2026-12-21, motor-noise with the linear planner).
// The first narx run of a plant trains its surrogate first, about a minute.
struct ExperimentInfo {
  const char* name;
  const char* what;
  const char* size;
  const char* time;
};
constexpr ExperimentInfo kExperimentInfo[] = {
    {"targets-24", "8 directions x 3 sizes from primary position (001)", "24 saccades", "2 s"},
    {"zero-initial", "random goals in the goal range from primary position (001 Fig. 5)", "199 saccades", "6 s"},
    {"continuous", "random goals, each saccade from where the last ended (001)", "298 saccades", "9 s"},
    {"horizontal-continuous", "horizontal goals, chained (001 Fig. 12)", "202 saccades", "6 s"},
    {"stimulation-lr-mr", "LR and MR pulses from 13 elevations: torsion against r_y (001 Fig. 15)", "26 physics runs",
     "2 s"},
    {"stimulation-so", "SO pulses from 10 azimuths: torsion against r_z (002 Fig. S8)", "10 physics runs", "1 s"},
    {"half-angle", "LR and MR pulses from 13 elevations: the half-angle rule (002 Figs. S9-S10)", "26 physics runs",
     "1 s"},
    {"preferred-torsion", "the plant's cheapest torsion per gaze (pretension only)", "a grid of holds", "1 s"},
    {"motor-noise",
     "motor noise: 12 goals, each planned aware and unaware of it, Monte Carlo executions (docs/motor-noise.md)",
     "24 plans x 200 executions", "1 s linear"},
};

void print_experiment_list() {
  std::printf("%-22s %-26s %-12s %s\n", "experiment", "size", "time", "what (times: 2 cores, narx, surrogate cached)");
  for (const std::string& n : experiment_names()) {
    const ExperimentInfo* info = nullptr;
    for (const ExperimentInfo& i : kExperimentInfo)
      if (n == i.name) info = &i;
    if (info)
      std::printf("%-22s %-26s ~%-11s %s\n", info->name, info->size, info->time, info->what);
    else
      std::printf("%s\n", n.c_str());
  }
}

struct ExperimentCmd {
  std::string name, planner = default_planner_name(), out, surrogate, config;
  unsigned seed = 1;
  bool restart = false;
  ReportOptions report;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  PlanOptions plan;
};

// The command that resumes this run, for the sentence of an interrupt.
std::string again(const ExperimentCmd& o, const std::filesystem::path& out) {
  return "eyeplant experiment " + o.name + " ... --out " + out.string();
}

// Plans the paradigm's saccades in process with [n/N] lines (at most one a second, and every failure) and the time
// left.
ExperimentResult run_saccades(const ExperimentCmd& o, ExperimentSetup& s) {
  s.provenance = provenance(s.plant, o.planner, "", o.seed, s.base);
  check_run_directory(s,
                      {"surrogate_hash"});  // a folder of other options is refused before a surrogate is trained for it
  PlannerSet set(s.plant, o.surrogate, [](const std::string& m) { spdlog::info("{}", m); });
  const Planner& planner = set.planner(o.planner);
  s.provenance =
      provenance(s.plant, o.planner, needs_surrogate(o.planner) ? surrogate_hash(set.surrogate()) : "", o.seed, s.base);
  const std::size_t total = saccades_planned(s);
  const std::size_t resumed = own_run_directory(s);  // refuses a folder of other options before anything is planned
  s.restart = false;
  say_resumed(resumed, total, s.out.string());
  LocalSaccades saccades(planner, set.model(), o.threads);
  spdlog::info("{}: the {} planner into {} on {} thread(s)", o.name, o.planner, s.out.string(), o.threads);
  const ProgressClock clock(total);
  std::size_t done = resumed, fresh = 0;
  auto last = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  return run_experiment(s, &saccades, local_physics(set.model()),
                        [&](std::size_t, const std::string& name, const Saccade* r, const std::string&) {
                          if (!r) return;  // an earlier run's, counted in `resumed`
                          ++done, ++fresh;
                          const auto now = std::chrono::steady_clock::now();
                          if (r->ok() && done < total && now - last < std::chrono::seconds(1)) return;
                          last = now;
                          if (r->ok())
                            std::printf("%s %s: D %d ms, error %.3f deg; %s\n", clock.counter(done).c_str(),
                                        name.c_str(), r->plan.duration_ms, r->execution.metrics.final_error_deg,
                                        clock.left(done, fresh).c_str());
                          else
                            std::printf("%s %s: %s: %s; %s\n", clock.counter(done).c_str(), name.c_str(),
                                        to_string(r->status), r->message.c_str(), clock.left(done, fresh).c_str());
                          std::fflush(stdout);
                        });
}

void run(const ExperimentCmd& o) {
  if (o.name == "list") {
    print_experiment_list();
    return;
  }
  check_experiment_name(o.name);
  ExperimentSetup s;
  s.name = o.name;
  s.seed = o.seed;
  s.out = o.out.empty() ? "experiment-" + o.name : o.out;
  s.base = plan_base(o.plan);
  s.plant = plant_params_or_default(o.config);
  s.restart = o.restart;
  if (!plans_saccades(o.name)) {  // no plans: the pretension and the physics of this process
    const InterruptReport interrupts(
        [&] { return "nothing of " + o.name + " is kept (its runs are written at the end); run it again"; });
    const PlantModel model(s.plant);
    s.provenance = provenance(s.plant, "", "", o.seed, s.base);
    const ExperimentResult r = interrupts.keeping([&] { return run_experiment(s, nullptr, local_physics(model)); });
    write_experiment_report(s.out, r, o.report);
    print_comparison(r.comparison);
    std::printf("\nresults in %s (summary.json, the runs' samples as CSV, figures/)\n", s.out.c_str());
    return;
  }
  const InterruptReport interrupts([&] { return kept_in(s.out, saccades_planned(s), again(o, s.out)); });
  const ExperimentResult r = interrupts.keeping([&] {
    ExperimentResult run = run_saccades(o, s);
    write_experiment_report(s.out, run, o.report);
    return run;
  });
  print_comparison(r.comparison);
  if (!is_paradigm(o.name)) {
    std::printf("\nresults in %s (summary.json, its CSV, figures/)\n", s.out.c_str());
    return;
  }
  const std::size_t planned = r.planned, analysed = std::get<SaccadeAnalysis>(r.data).saccades;
  std::printf(
      "\n%zu of %zu saccades planned and analysed; results in %s (saccades.csv, trajectories/, summary.json, "
      "figures/)\n",
      analysed, planned, s.out.c_str());
  if (analysed < planned)
    throw std::runtime_error(std::to_string(planned - analysed) + " plan(s) failed; their status is in saccades.csv");
}
}  // namespace

void add_experiment_command(CLI::App& app) {
  auto o = std::make_shared<ExperimentCmd>();
  auto* cmd = app.add_subcommand(
      "experiment",
      "Run a paradigm or experiment of the seeds in process and analyse it (`experiment list` names them)");
  cmd->add_option("name", o->name, "experiment, or 'list'")->required();
  cmd->add_option("--planner", o->planner, planner_help())->capture_default_str();
  cmd->add_option("--out", o->out, "output directory (default experiment-NAME); an existing one is resumed");
  cmd->add_option("--seed", o->seed, "seed of the paradigm's goals")->capture_default_str();
  cmd->add_option("--surrogate", o->surrogate, "surrogate model file (default: the plant's cached one)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--threads", o->threads, "saccades planned at once (the results do not depend on it)")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  add_plan_options(*cmd, o->plan);
  add_config_option(*cmd, o->config);
  add_restart_flag(*cmd, o->restart);
  add_figures_option(*cmd, o->report.figures);
  cmd->callback([o] { run(*o); });
}

}  // namespace eyeplant::cli
