// `eyeplant fit SPEC.json --out DIR`: a planner's and plant's free parameters fitted to measured saccades
// (core/experiments/fit.hpp, docs/fit.md), every evaluation's saccades planned and executed through the servers as a
// sweep's cells are (or in this process with --local), kept in DIR/evaluations.jsonl for a rerun to reuse.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <memory>

#include "cli_common.hpp"
#include "commands.hpp"
#include "eyeplant/experiments/fit.hpp"
#include "eyeplant/io/fit_json.hpp"
#include "eyeplant/planners/planner_set.hpp"
#include "eyeplant/remote/remote_saccades.hpp"
#include "eyeplant/surrogate/narx.hpp"

namespace eyeplant::cli {

namespace {
struct FitCmd {
  std::string spec, out, surrogate;
  int in_flight = 16, threads = 1;
  bool local = false;
  client::RemoteOptions dds;
};

// Plans in this process: one planner set per plant, the last one kept (most evaluations change weights alone).
class LocalFitService {
 public:
  explicit LocalFitService(const FitCmd& o) : o_(o) {}
  void operator()(const SweepCell& cell, const std::vector<PlanRequest>& requests, const SaccadeService::Done& done) {
    PlannerSet& set = planners(cell);
    LocalSaccades(set.planner(cell.planner), set.model(), o_.threads).run(requests, done);
  }
  std::string surrogate_hash_of(const SweepCell& cell) {
    return needs_surrogate(cell.planner) ? surrogate_hash(planners(cell).surrogate()) : "";
  }

 private:
  PlannerSet& planners(const SweepCell& cell) {
    if (!set_ || plant_ != cell.plant_json) {
      set_.reset();
      set_ =
          std::make_unique<PlannerSet>(cell.plant, o_.surrogate, [](const std::string& m) { spdlog::info("{}", m); });
      plant_ = cell.plant_json;
    }
    return *set_;
  }
  const FitCmd& o_;
  std::unique_ptr<PlannerSet> set_;
  std::string plant_;
};

void run(const FitCmd& o) {
  const FitSpec spec = load_fit_spec(o.spec);  // every refusal before any work
  const std::filesystem::path dir = o.out;
  hold_spec_in(dir, spec.source, "fit");
  const InterruptReport interrupts([&] {
    return "the evaluations done are kept in " + (dir / "evaluations.jsonl").string() +
           "; run the same command to resume (they are reused)";
  });
  std::unique_ptr<client::RemoteClient> client;
  std::shared_ptr<LocalFitService> local;
  FitService service;
  if (o.local) {
    local = std::make_shared<LocalFitService>(o);
    service = [local](const SweepCell& c, const std::vector<PlanRequest>& r, const SaccadeService::Done& d) {
      (*local)(c, r, d);
    };
  } else {
    client = std::make_unique<client::RemoteClient>(o.dds);
    client->wait_for_servers();
    service = [&](const SweepCell& c, const std::vector<PlanRequest>& r, const SaccadeService::Done& d) {
      client::RemoteSaccades(*client, c.planner, o.in_flight, c.plant_json).run(r, d);
    };
  }
  std::printf("fit of %zu parameter(s) to %zu saccade(s) of %s (fitted: %zu column(s)), %s, into %s\n",
              spec.free.size(), spec.rows.size(), spec.data_file.c_str(), spec.fitted.size(),
              o.local ? "in this process" : "through the servers", dir.c_str());
  FitEvaluations evaluations(dir / "evaluations.jsonl", spec, service, [](const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  });
  const FitResult result = run_fit(spec, evaluations);
  // the optimum's saccades once more, whole, for the figures
  const SweepCell best = fit_cell(spec, result.optimum);
  std::vector<PlanRequest> requests = fit_requests(spec, best);
  for (std::size_t i = 0; i < requests.size(); ++i) requests[i].execution.noise_seed = i + 1;
  std::vector<Saccade> saccades(requests.size());
  std::set<std::string> servers;
  service(best, requests, [&](std::size_t i, Saccade s, const std::string& source) {
    saccades[i] = std::move(s);
    servers.insert(source);
  });
  Provenance prov = provenance(best.plant, best.planner, local ? local->surrogate_hash_of(best) : "", 1, best.base);
  prov.servers.emplace(servers.begin(), servers.end());
  write_fit_results(dir, spec, result, spec.source, prov);
  write_fit_figures(dir, spec, result, requests, saccades);
  std::printf("fit: objective %.6g at the start, %.6g at the optimum, after %zu evaluation(s) (%zu reused)\n",
              result.objective_start, result.objective_optimum, result.calls + result.calls_for_intervals,
              result.reused);
  for (std::size_t k = 0; k < spec.free.size(); ++k) {
    std::printf("  %-40s %.6g", spec.free[k].name.c_str(), result.optimum[k]);
    if (!result.intervals.empty())
      std::printf("  (95 %% profile interval %.6g .. %.6g)", result.intervals[k].low, result.intervals[k].high);
    std::printf("\n");
  }
  for (const FitColumnError& c : fit_column_errors(spec, result))
    std::printf("  %-22s %-9s rms relative error %s over %d row(s)\n", kFitColumns[c.column],
                c.fitted ? "fitted" : "predicted",
                c.rms_relative_error ? nlohmann::json(*c.rms_relative_error).dump().c_str() : "null", c.rows);
  std::printf("results in %s (fit.json, table.csv, evaluations.jsonl, figures/)\n", dir.c_str());
}
}  // namespace

void add_fit_command(CLI::App& app) {
  auto o = std::make_shared<FitCmd>();
  auto* cmd = app.add_subcommand(
      "fit",
      "Fit free parameters of the planner and plant to measured saccades (SPEC.json, docs/fit.md), through the "
      "servers; a rerun into DIR reuses the evaluations done");
  cmd->add_option("spec", o->spec, "the fit's spec (JSON; docs/fit.md)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "output directory (fit.json, table.csv, evaluations.jsonl, figures/)")->required();
  cmd->add_option("--in-flight", o->in_flight, "requests outstanding at once")
      ->capture_default_str()
      ->check(CLI::Range(1, 1024));
  cmd->add_flag("--local", o->local, "plan in this process instead of through the servers");
  cmd->add_option("--threads", o->threads, "with --local: saccades planned at once")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_option("--surrogate", o->surrogate, "with --local: surrogate model file (default: the plant's cached one)")
      ->check(CLI::ExistingFile);
  add_dds_options(*cmd, o->dds);
  cmd->callback([o] { run(*o); });
}

}  // namespace eyeplant::cli
