// `eyeplant batch`: many plans through the servers at once, results written as they arrive, resumable.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "io/csv.hpp"
#include "experiments/experiment.hpp"
#include "io/saccade_table.hpp"
#include "paradigms/targets.hpp"

namespace eyeplant::cli {

namespace {
struct BatchCmd {
  std::string experiment, goals, out, planner = "narx", durations;
  int in_flight = 8;
  client::RemoteOptions dds;
};

struct Item {
  std::string name;
  PlanRequest request;
};

std::vector<Item> load_items(const BatchCmd& o) {
  std::vector<Item> items;
  if (!o.experiment.empty()) {
    if (o.experiment != "targets-24")
      throw CLI::ValidationError("--experiment", "unknown experiment '" + o.experiment + "' for a batch (known: targets-24)");
    for (const Target& t : targets_24()) {
      PlanRequest r;
      r.goal = t.goal;
      items.push_back({t.name, r});
    }
  } else {
    const CsvTable t = read_csv(o.goals);
    const int gaz = t.column("goal_az_deg"), gel = t.column("goal_el_deg"), saz = t.column("start_az_deg"), sel = t.column("start_el_deg");
    if (gaz < 0 || gel < 0) throw std::invalid_argument("'" + o.goals + "' needs the columns goal_az_deg,goal_el_deg (start_az_deg,start_el_deg optional)");
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      // beyond 90 deg an angle would wrap onto another gaze; the server checks its own goal range
      for (int c : {gaz, gel, saz, sel})
        if (c >= 0 && std::abs(t.rows[i][c]) >= 90.0)
          throw std::invalid_argument("'" + o.goals + "' row " + std::to_string(i + 2) + ": " + t.header[c] + " = " +
                                      std::to_string(t.rows[i][c]) + " deg is not a gaze angle (beyond +-90 deg)");
      PlanRequest r;
      r.goal = rvec_from_az_el_deg(t.rows[i][gaz], t.rows[i][gel]);
      if (saz >= 0 && sel >= 0) r.start = rvec_from_az_el_deg(t.rows[i][saz], t.rows[i][sel]);
      items.push_back({"g" + std::to_string(i), r});
    }
  }
  if (!o.durations.empty())
    for (Item& it : items) it.request.durations_ms = parse_durations(o.durations);
  return items;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5)];
}

void run(const BatchCmd& o) {
  const std::vector<Item> items = load_items(o);
  SaccadeTable table(o.out);
  if (!table.done().empty()) spdlog::info("resuming: {} of {} saccades already in {}", table.done().size(), items.size(), o.out);
  std::vector<PlanRequest> requests;
  for (const Item& it : items) requests.push_back(it.request);
  client::RemoteClient c(o.dds);
  c.wait_for_servers();
  spdlog::info("{} server(s) found; planning {} saccade(s) with '{}', {} in flight", c.live_servers().size(),
               items.size() - table.done().size(), o.planner, o.in_flight);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<double> errors, plan_ms, peak, duration;
  int slack = 0, settled = 0, failed = 0;
  std::size_t done = table.done().size();
  std::map<std::string, int> per_server;
  c.plan_all(requests, o.planner, o.in_flight, [&](const client::RemotePlan& p) {
    const Saccade& r = p.saccade;
    table.add(p.index, items[p.index].name, requests[p.index], r, p.server_id);
    ++done;
    ++per_server[p.server_id];
    const SaccadeMetrics& m = r.execution.metrics;
    if (!r.ok()) {
      ++failed;
      std::printf("[%zu/%zu] %-6s %s: %s\n", done, items.size(), items[p.index].name.c_str(), to_string(r.status), r.message.c_str());
    } else {
      errors.push_back(m.final_error_deg);
      plan_ms.push_back(r.plan.plan_time_ms);
      peak.push_back(m.peak_velocity_deg_s);
      duration.push_back(r.plan.duration_ms);
      slack += m.slack;
      settled += m.settles;
      std::printf("[%zu/%zu] %-6s D %3d ms  error %6.3f deg  peak %4.0f deg/s  slack %s  %s  (%s, %.1f ms)\n", done, items.size(),
                  items[p.index].name.c_str(), r.plan.duration_ms, m.final_error_deg, m.peak_velocity_deg_s, m.slack ? "yes" : "no ",
                  m.settles ? "settles" : "drifts ", p.server_id.c_str(), r.plan.plan_time_ms);
    }
    std::fflush(stdout);
  }, table.done());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // the same analysis as `eyeplant experiment`, over everything in DIR (this run and any earlier one)
  const nlohmann::json analysis = write_results(o.out, load_records(o.out), o.experiment.empty() ? "goals" : o.experiment);
  nlohmann::json summary = {{"planner", o.planner}, {"saccades", items.size()}, {"answered_now", errors.size() + failed},
                            {"failed", failed}, {"final_error_deg", {{"p50", percentile(errors, 0.5)}, {"max", percentile(errors, 1.0)}}},
                            {"duration_ms", {{"min", percentile(duration, 0.0)}, {"max", percentile(duration, 1.0)}}},
                            {"peak_velocity_deg_s", {{"min", percentile(peak, 0.0)}, {"max", percentile(peak, 1.0)}}},
                            {"slack", slack}, {"settled", settled}, {"plan_time_ms_p50", percentile(plan_ms, 0.5)},
                            {"wall_s", wall}, {"servers", per_server}};
  nlohmann::json all = analysis;
  all["batch"] = summary;
  std::ofstream(std::filesystem::path(o.out) / "summary.json") << all.dump(2) << "\n";
  std::printf("summary: %zu saccade(s) planned in %.2f s on %zu server(s): final error p50 %.3f deg, max %.3f deg; duration %.0f-%.0f ms; "
              "peak velocity %.0f-%.0f deg/s; slack in %d, settled %d, failed %d; plan time p50 %.1f ms; results in %s\n",
              errors.size() + failed, wall, per_server.size(), percentile(errors, 0.5), percentile(errors, 1.0), percentile(duration, 0.0),
              percentile(duration, 1.0), percentile(peak, 0.0), percentile(peak, 1.0), slack, settled, failed, percentile(plan_ms, 0.5),
              o.out.c_str());
  if (!o.experiment.empty()) print_comparison(analysis);
  if (failed > 0) throw std::runtime_error(std::to_string(failed) + " plan(s) failed; see saccades.csv");
}
}  // namespace

void add_batch_command(CLI::App& app) {
  auto o = std::make_shared<BatchCmd>();
  auto* cmd = app.add_subcommand("batch", "Plan many saccades through the servers, writing results as they arrive (resumable)");
  auto* ex = cmd->add_option("--experiment", o->experiment, "a paradigm: targets-24");
  auto* goals = cmd->add_option("--goals", o->goals, "CSV with goal_az_deg,goal_el_deg (and start_az_deg,start_el_deg)")->check(CLI::ExistingFile);
  ex->excludes(goals);
  cmd->add_option("--out", o->out, "output directory (saccades.csv, trajectories/, summary.json); an existing one is resumed")->required();
  cmd->add_option("--in-flight", o->in_flight, "requests outstanding at once")->capture_default_str()->check(CLI::Range(1, 1024));
  cmd->add_option("--planner", o->planner, "narx or linear")->capture_default_str();
  cmd->add_option("--durations", o->durations, "candidate durations in ms (default: the planner's 30:20:210)");
  add_dds_options(*cmd, o->dds);
  cmd->callback([o, ex, goals] {
    if (ex->count() + goals->count() == 0) throw CLI::ValidationError("batch", "give --experiment NAME or --goals FILE.csv");
    run(*o);
  });
}

}  // namespace eyeplant::cli
