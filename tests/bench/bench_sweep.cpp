// A sweep through the service against the same cells in process (issue 14), printed, not pass/fail: a 3 x 3 grid
// of beta and the energy weight on zero-initial (9 x 199 plans, narx), run (a) in this process, one cell after
// another on one thread; (b) through one server with 1 worker, one cell at a time; (c) through one server with 2
// workers and through two servers of 1 worker each, two cells at a time. Wall time and plans per second.
// Run: build/bin/eyeplant_bench_sweep [--surrogate FILE] (default: the plant's cached surrogate)
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "eyeplant/experiments/experiment_run.hpp"
#include "eyeplant/planners/planner_set.hpp"
#include "process.hpp"

using namespace eyeplant;

namespace {
const char* kSpec = R"({"experiment": "zero-initial", "planner": "narx",
  "grid": {"beta": [0.0034, 0.0068, 0.0136], "weights.energy": [0.0, 0.05, 0.2]}})";

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The sweep through `servers` (id, workers) in its own domain; wall seconds.
double through_servers(const std::string& dir, int domain, const std::vector<std::pair<std::string, int>>& servers,
                       int parallel, const std::string& surrogate) {
  std::filesystem::create_directories(dir);
  std::vector<std::unique_ptr<test::Process>> running;
  for (const auto& [id, workers] : servers) {
    std::vector<std::string> argv = {EYEPLANT_SERVER_BIN,
                                     "--id",
                                     id,
                                     "--workers",
                                     std::to_string(workers),
                                     "--domain",
                                     std::to_string(domain),
                                     "--dds-config",
                                     EYEPLANT_DDS_CONFIG};
    if (!surrogate.empty()) argv.insert(argv.end(), {"--surrogate", surrogate});
    running.push_back(std::make_unique<test::Process>(argv, dir + "/" + id + ".log"));
  }
  for (auto& s : running)
    if (!test::eventually([&] { return s->output().find("ready in domain") != std::string::npos; },
                          std::chrono::seconds(300))) {
      std::fprintf(stderr, "a server did not start: %s\n", s->output().c_str());
      std::exit(1);
    }
  const std::string spec = dir + "/spec.json", out = dir + "/out";
  std::ofstream(spec) << kSpec;
  const auto t0 = std::chrono::steady_clock::now();
  const auto [rc, log] = test::run(
      {EYEPLANT_BIN, "sweep", spec, "--out", out, "--parallel", std::to_string(parallel), "--in-flight", "8",
       "--domain", std::to_string(domain), "--dds-config", EYEPLANT_DDS_CONFIG, "--discovery-timeout-s", "60"},
      dir + "/sweep.log", std::chrono::seconds(1800));
  const double s = seconds_since(t0);
  if (rc != 0) {
    std::fprintf(stderr, "the sweep failed: %s\n", log.c_str());
    std::exit(1);
  }
  return s;
}
}  // namespace

int main(int argc, char** argv) {
  std::string surrogate;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--surrogate") == 0) surrogate = argv[i + 1];
  const std::string dir = test::test_dir("bench_sweep");
  setenv("XDG_CACHE_HOME", (dir + "/cache").c_str(),
         0);  // the caller's cache when it has one (the trained default surrogate)
  const double plans = 9 * 199;

  // (a) in this process, one cell after another, one thread
  PlannerSet set(default_plant_params(), surrogate);
  const Planner& narx = set.planner("narx");
  const auto t0 = std::chrono::steady_clock::now();
  int cell = 0;
  for (double beta : {0.0034, 0.0068, 0.0136})
    for (double energy : {0.0, 0.05, 0.2}) {
      ExperimentSetup s;
      s.name = "zero-initial";
      s.out = dir + "/local/" + std::to_string(cell++);
      s.base.weights.beta = beta;
      s.base.weights.lambda[static_cast<int>(CostTerm::Energy)] = energy;
      s.plant = default_plant_params();
      LocalSaccades one(narx, set.model(), 1);
      write_experiment_report(s.out, run_experiment(s, &one, local_physics(set.model())));
    }
  const double local = seconds_since(t0);
  std::printf("in process: %.1f s\n", local);
  std::fflush(stdout);
  const double one = through_servers(dir + "/one", 160, {{"w1", 1}}, 1, surrogate);
  const double two_workers = through_servers(dir + "/two-workers", 161, {{"w2", 2}}, 2, surrogate);
  const double two_servers = through_servers(dir + "/two-servers", 162, {{"a", 1}, {"b", 1}}, 2, surrogate);
  std::printf("sweep of 3 x 3 cells of zero-initial (%.0f narx plans), 2 cores:\n", plans);
  std::printf("  %-48s %7.1f s  %6.0f plans/s\n", "in process, one cell after another, 1 thread", local, plans / local);
  std::printf("  %-48s %7.1f s  %6.0f plans/s  %.2fx the in-process time\n", "1 server, 1 worker, 1 cell at a time",
              one, plans / one, one / local);
  std::printf("  %-48s %7.1f s  %6.0f plans/s  %.2fx faster than in process\n",
              "1 server, 2 workers, 2 cells at a time", two_workers, plans / two_workers, local / two_workers);
  std::printf("  %-48s %7.1f s  %6.0f plans/s  %.2fx faster than in process\n",
              "2 servers, 1 worker each, 2 cells at a time", two_servers, plans / two_servers, local / two_servers);
  return 0;
}
