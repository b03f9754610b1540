// `eyeplant batch`: an experiment of the seeds (any that `eyeplant experiment` runs) or a goals file, through the
// servers: many plans at once, spread over every live server, results written as they arrive, resumable. The same
// paradigm code, files and analysis as `eyeplant experiment` (core/experiments/experiment_run).
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/experiments/experiment_run.hpp"
#include "eyeplant/io/experiment_json.hpp"
#include "eyeplant/remote/remote_saccades.hpp"

namespace eyeplant::cli {

namespace {
struct BatchCmd {
  std::string experiment, goals, out, planner = default_planner_name(), config;
  unsigned seed = 1;
  int in_flight = 8;
  bool restart = false;
  ReportOptions report;
  PlanOptions plan;
  client::RemoteOptions dds;
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5)];
}

// Per-saccade lines as replies arrive, and the batch's own figures for summary.json.
struct Tally {
  std::size_t total = 0, done = 0, resumed = 0;
  ProgressClock clock{0};
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now(), last_reply = start;
  std::vector<double> errors, plan_ms, peak, duration;
  int slack = 0, settled = 0, failed = 0;
  std::map<std::string, int> per_server;

  void add(const std::string& name, const Saccade& r, const std::string& server) {
    ++done;
    ++per_server[server];
    last_reply = std::chrono::steady_clock::now();
    const SaccadeMetrics& m = r.execution.metrics;
    if (!r.ok()) {
      ++failed;
      std::printf("%s %-6s %s: %s; %s\n", clock.counter(done).c_str(), name.c_str(), to_string(r.status),
                  r.message.c_str(), clock.left(done, done - resumed).c_str());
    } else {
      errors.push_back(m.final_error_deg);
      plan_ms.push_back(r.plan.plan_time_ms);
      peak.push_back(m.peak_velocity_deg_s);
      duration.push_back(r.plan.duration_ms);
      slack += m.slack;
      settled += m.settles;
      std::printf("%s %-6s D %3d ms  error %6.3f deg  peak %4.0f deg/s  slack %s  %s  (%s, %.1f ms); %s\n",
                  clock.counter(done).c_str(), name.c_str(), r.plan.duration_ms, m.final_error_deg,
                  m.peak_velocity_deg_s, m.slack ? "yes" : "no ", m.settles ? "settles" : "drifts ", server.c_str(),
                  r.plan.plan_time_ms, clock.left(done, done - resumed).c_str());
    }
    std::fflush(stdout);
  }
  // From the start to the last reply: the batch's rate through the servers (its analysis and figures come after).
  double planning_s() const { return std::chrono::duration<double>(last_reply - start).count(); }
  nlohmann::json json(double wall) const {
    return {{"answered_now", errors.size() + static_cast<std::size_t>(failed)},
            {"failed", failed},
            {"final_error_deg", {{"p50", percentile(errors, 0.5)}, {"max", percentile(errors, 1.0)}}},
            {"duration_ms", {{"min", percentile(duration, 0.0)}, {"max", percentile(duration, 1.0)}}},
            {"peak_velocity_deg_s", {{"min", percentile(peak, 0.0)}, {"max", percentile(peak, 1.0)}}},
            {"slack", slack},
            {"settled", settled},
            {"plan_time_ms_p50", percentile(plan_ms, 0.5)},
            {"planning_s", planning_s()},
            {"wall_s", wall},
            {"servers", per_server}};
  }
};

void run(const BatchCmd& o) {
  if (!o.experiment.empty()) check_experiment_name(o.experiment);
  const std::string name = o.experiment.empty() ? "goals" : o.experiment;
  ExperimentSetup s;
  s.name = name;
  s.seed = o.seed;
  s.out = o.out;
  s.base = plan_base(o.plan);
  s.plant = plant_params_or_default(o.config);
  const std::string plant = plant_for_request(o.config);  // checked before any server is sought
  s.goals_file = o.goals;
  const Paradigm from_file =
      o.goals.empty() ? Paradigm{} : goals_paradigm(o.goals);  // a bad file is refused before any server is sought
  s.restart = o.restart;
  const std::size_t total = saccades_planned(s);
  const InterruptReport interrupts([&] { return kept_in(s.out, total, "eyeplant batch ... --out " + s.out.string()); });
  s.provenance = provenance(s.plant, o.planner, "", o.seed, s.base);
  Tally tally;
  tally.total = total;
  tally.resumed = tally.done = own_run_directory(s);  // refuses a folder of other options before any server is sought
  s.restart = false;
  client::RemoteClient c(o.dds);
  c.wait_for_servers();
  client::RemoteSaccades saccades(c, o.planner, o.in_flight, plant);
  s.provenance.servers = c.live_servers();
  tally.clock = ProgressClock(total);
  say_resumed(tally.resumed, total, o.out);
  spdlog::info("{} server(s) found; {} with '{}', {} in flight", c.live_servers().size(), name, o.planner, o.in_flight);
  const ExperimentProgress progress = [&](std::size_t, const std::string& saccade, const Saccade* r,
                                          const std::string& server) {
    if (r) tally.add(saccade, *r, server);  // an earlier run's are counted in tally.resumed
  };
  const auto t0 = tally.start = tally.last_reply = std::chrono::steady_clock::now();
  nlohmann::json batch;
  const ExperimentResult result = interrupts.keeping([&] {
    ExperimentResult r = run_experiment(s, &saccades, client::remote_physics(c, plant), progress);
    write_experiment_report(s.out, r, o.report);
    // summary.json again, with the tally of what was planned, analysed, written and drawn
    batch = tally.json(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    nlohmann::json summary = experiment_summary_json(r, r.provenance);
    summary["batch"] = batch;
    write_file_atomically(s.out / "summary.json", summary.dump(2) + "\n");
    return r;
  });
  const double wall = batch["wall_s"], planning = batch["planning_s"];
  if (total > 0 && tally.resumed >= total)
    std::printf(
        "%s was finished already: nothing planned now (--restart plans it again); its %zu saccades analysed again\n",
        o.out.c_str(), total);
  else if (total > 0)
    std::printf(
        "summary: %zu saccade(s) planned in %.2f s on %zu server(s) (analysed, written and drawn in %.2f s more): "
        "final "
        "error p50 %.3f deg, max %.3f deg; settled %d, failed %d; plan time p50 %.1f ms; results in %s\n",
        tally.errors.size() + static_cast<std::size_t>(tally.failed), planning, tally.per_server.size(),
        wall - planning, percentile(tally.errors, 0.5), percentile(tally.errors, 1.0), tally.settled, tally.failed,
        percentile(tally.plan_ms, 0.5), o.out.c_str());
  if (!o.experiment.empty()) print_comparison(result.comparison);
  if (tally.failed > 0) throw std::runtime_error(std::to_string(tally.failed) + " plan(s) failed; see saccades.csv");
}
}  // namespace

void add_batch_command(CLI::App& app) {
  auto o = std::make_shared<BatchCmd>();
  auto* cmd = app.add_subcommand(
      "batch", "Run an experiment or a goals file through the servers, writing results as they arrive (resumable)");
  auto* ex = cmd->add_option("--experiment", o->experiment, "any experiment of `eyeplant experiment list`");
  auto* goals = cmd->add_option("--goals", o->goals, "CSV with goal_az_deg,goal_el_deg")->check(CLI::ExistingFile);
  ex->excludes(goals);
  cmd->add_option("--out", o->out, "output directory (the files of `eyeplant experiment`); an existing one is resumed")
      ->required();
  cmd->add_option("--seed", o->seed, "seed of the paradigm's goals")->capture_default_str();
  cmd->add_option("--in-flight", o->in_flight, "requests outstanding at once")
      ->capture_default_str()
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--planner", o->planner, planner_help())->capture_default_str();
  add_plan_options(*cmd, o->plan);
  add_restart_flag(*cmd, o->restart);
  add_figures_option(*cmd, o->report.figures);
  add_dds_options(*cmd, o->dds);
  add_config_option(*cmd, o->config,
                    "the plant every request names (sent to the servers, which train its surrogate if need be); "
                    "default: each server's own");
  cmd->callback([o, ex, goals] {
    if (ex->count() + goals->count() == 0) throw CLI::ValidationError("give --experiment NAME or --goals FILE.csv");
    run(*o);
  });
}

}  // namespace eyeplant::cli
