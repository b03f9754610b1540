// `eyeplant fit` through one and through two servers (issue 32), printed, not pass/fail: the same fit of 12 human-like
// saccades on the narx planner (beta and the energy weight free, 60 evaluations, no intervals) through one server
// of 1 worker and through two servers of 1 worker each, every evaluation computed anew. Evaluations per second over
// the time the evaluations took (fit.json's seconds_computing), and the whole command's wall time (with its start, the
// optimum's run again and the figures).
// Run: build/bin/eyeplant_bench_fit [--surrogate FILE] (default: the plant's cached surrogate)
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "process.hpp"

using namespace eyeplant;

namespace {
struct Timing {
  double wall = 0.0, computing = 0.0;
  double evaluations = 0.0;
};

Timing fit_through(const std::string& dir, int domain, const std::vector<std::string>& servers,
                   const std::string& surrogate) {
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::vector<std::unique_ptr<test::Process>> running;
  for (const std::string& id : servers) {
    std::vector<std::string> argv = {
        EYEPLANT_SERVER_BIN, "--id", id, "--workers", "1", "--domain", std::to_string(domain), "--dds-config",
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
  {
    std::ofstream d(dir + "/data.csv");
    d << "amplitude_deg,direction_deg,duration_ms\n";
    for (int i = 0; i < 12; ++i) d << 5 + 2 * i << "," << (i % 2 ? 90 : 0) << "," << 21 + 2.2 * (5 + 2 * i) << "\n";
  }
  std::ofstream(dir + "/spec.json") << R"({"data": "data.csv", "fit": ["duration_ms"], "planner": "narx",
    "free": {"beta": [0.002, 0.05], "weights.energy": [0, 1]}, "max_evaluations": 60, "intervals": false})";
  const auto t0 = std::chrono::steady_clock::now();
  const auto [rc, log] = test::run({EYEPLANT_BIN, "fit", dir + "/spec.json", "--out", dir + "/out", "--domain",
                                    std::to_string(domain), "--dds-config", EYEPLANT_DDS_CONFIG},
                                   dir + "/fit.log", std::chrono::seconds(1800));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (rc != 0) {
    std::fprintf(stderr, "the fit failed: %s\n", log.c_str());
    std::exit(1);
  }
  std::ifstream in(dir + "/out/fit.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  return {s, j["evaluations"]["seconds_computing"].get<double>(), j["evaluations"]["computed_now"].get<double>()};
}
}  // namespace

int main(int argc, char** argv) {
  std::string surrogate;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--surrogate") == 0) surrogate = argv[i + 1];
  const std::string dir = test::test_dir("bench_fit");
  setenv("XDG_CACHE_HOME", (dir + "/cache").c_str(), 0);
  const Timing one = fit_through(dir + "/one", 218, {"a"}, surrogate);
  const Timing two = fit_through(dir + "/two", 219, {"a", "b"}, surrogate);
  std::printf("fit of 12 saccades, narx, servers of 1 worker, 2 cores:\n");
  for (const auto& [name, t] : {std::pair{"1 server", one}, std::pair{"2 servers", two}})
    std::printf("  %-10s %3.0f evaluations in %5.1f s: %5.2f evaluations/s, %4.0f plans/s (the command: %.1f s)\n",
                name, t.evaluations, t.computing, t.evaluations / t.computing, 12 * t.evaluations / t.computing,
                t.wall);
  std::printf("  two servers: %.2fx the evaluations per second of one\n",
              (two.evaluations / two.computing) / (one.evaluations / one.computing));
  return 0;
}
