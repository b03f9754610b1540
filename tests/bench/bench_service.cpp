// The DDS service's figures (issue 6), printed, not pass/fail:
//  - step round trip through a server (one 1 ms physics step per request), p50 and p99, in five rounds that
//    alternate with Cyclone's own ddsperf ping-pong on the same configuration, and their ratio;
//  - plans per second with 1 and 2 workers, with 3 batch client processes at once.
// Run: build/bin/eyeplant_bench_service [--surrogate FILE]   (default: the plant's cached surrogate)
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>

#include "../integration/process.hpp"
#include "remote/remote_client.hpp"

using namespace eyeplant;
using eyeplant::test::Process;

namespace {
double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5)];
}

struct RoundTrip {
  double p50, p99;
};

// ddsperf ping-pong on the same DDS configuration (another domain), `mode` "listener" or "waitset" on the ping
// side, samples of `size` bytes (ddsperf's default is 12).
std::optional<RoundTrip> ddsperf(const std::string& dir, const std::string& mode, int seconds, int size = 12) {
  setenv("CYCLONEDDS_URI", "file://" EYEPLANT_DDS_CONFIG, 1);
  Process pong({"/usr/bin/ddsperf", "-i", "201", "-D", std::to_string(seconds + 3), "pong"}, dir + "/pong.log");
  const auto [rc, out] = test::run({"/usr/bin/ddsperf", "-i", "201", "-D", std::to_string(seconds), "ping", "size", std::to_string(size), mode},
                                  dir + "/ping.log");
  unsetenv("CYCLONEDDS_URI");
  std::string last;
  std::istringstream lines(out);
  for (std::string l; std::getline(lines, l);)
    if (l.find(" 50% ") != std::string::npos) last = l;
  std::smatch m;
  if (rc != 0 || !std::regex_search(last, m, std::regex("50% ([0-9.]+)us 90% [0-9.]+us 99% ([0-9.]+)us"))) return std::nullopt;
  return RoundTrip{std::stod(m[1].str()), std::stod(m[2].str())};
}

std::unique_ptr<Process> server(const std::string& dir, int domain, int workers, const std::string& surrogate) {
  std::vector<std::string> argv = {EYEPLANT_SERVER_BIN, "--domain", std::to_string(domain), "--dds-config", EYEPLANT_DDS_CONFIG, "--workers",
                                   std::to_string(workers), "--id", "bench" + std::to_string(workers)};
  if (!surrogate.empty()) argv.insert(argv.end(), {"--surrogate", surrogate});
  auto p = std::make_unique<Process>(argv, dir + "/server" + std::to_string(workers) + ".log");
  test::eventually([&] { return p->output().find("ready in domain") != std::string::npos; }, std::chrono::seconds(600));
  return p;
}
}  // namespace

int main(int argc, char** argv) {
  const std::string surrogate = argc > 2 && std::strcmp(argv[1], "--surrogate") == 0 ? argv[2] : "";
  const std::string dir = test::test_dir("bench_service");
  // The step round trip against ddsperf ping-pong, in rounds that alternate the two: the round trip on this
  // 2-vCPU guest moves between two levels with where the kernel places the four threads, so one ratio from one
  // pair of measurements says little. Each round prints its own ratio; the summary gives the median.
  const int domain = 202;
  {
    const std::optional<RoundTrip> waitset = ddsperf(dir, "waitset", 3);
    if (waitset)
      std::printf("reference: ddsperf ping-pong with one hand-over on the ping side (waitset mode): p50 %.1f us, p99 %.1f us\n",
                  waitset->p50, waitset->p99);
    // a step request travels in a 204-byte UDP packet and its reply in 368 (strace), ddsperf's 12-byte samples in
    // 104: 200-byte samples carry as many bytes per round trip as a step
    const std::optional<RoundTrip> sized = ddsperf(dir, "listener", 3, 200);
    if (sized)
      std::printf("reference: ddsperf ping-pong with 200-byte samples (a step's bytes per round trip), listener mode: p50 %.1f us, "
                  "p99 %.1f us\n", sized->p50, sized->p99);
    auto srv = server(dir, domain, 1, surrogate);
    client::RemoteOptions o;
    o.domain = domain;
    o.dds_config = EYEPLANT_DDS_CONFIG;
    client::RemoteClient c(o);
    c.wait_for_servers();
    const std::string id = c.live_servers().front();
    const client::StepResult first = c.step(id, 0, false, Vec3::Zero(), {Vec6::Constant(2.0)});
    std::vector<double> all, ratios;
    for (int round = 1; round <= 5; ++round) {
      const std::optional<RoundTrip> transport = ddsperf(dir, "listener", 2);
      std::vector<double> us;
      for (int i = 0; i < 2000; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        const client::StepResult r = c.step(id, first.session, false, Vec3::Zero(), {Vec6::Constant(2.0)});
        us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
        if (r.status != 0) std::printf("step failed: %s\n", r.message.c_str());
      }
      all.insert(all.end(), us.begin(), us.end());
      const double p50 = percentile(us, 0.5);
      if (transport) {
        ratios.push_back(p50 / transport->p50);
        std::printf("round %d: ddsperf ping-pong (12-byte samples, listener mode) p50 %.1f us, p99 %.1f us; step round trip "
                    "(one 1 ms physics step) p50 %.1f us, p99 %.1f us; ratio %.2f\n",
                    round, transport->p50, transport->p99, p50, percentile(us, 0.99), ratios.back());
      } else {
        std::printf("round %d: ddsperf gave no latency line; step round trip p50 %.1f us, p99 %.1f us\n", round, p50,
                    percentile(us, 0.99));
      }
    }
    std::printf("step round trip through eyeplant-server over all rounds: p50 %.1f us, p99 %.1f us (n = %zu)\n",
                percentile(all, 0.5), percentile(all, 0.99), all.size());
    if (!ratios.empty())
      std::printf("step round trip / ddsperf round trip: median %.2f, best %.2f, worst %.2f over %zu rounds (goal: at most 2)\n",
                  percentile(ratios, 0.5), *std::min_element(ratios.begin(), ratios.end()),
                  *std::max_element(ratios.begin(), ratios.end()), ratios.size());
  }
  // throughput: 3 batch clients at once, kGoals nonlinear plans each (3 durations); long enough (about a second of
  // planning per worker count) that one scheduling hiccup does not decide the comparison
  constexpr int kGoals = 240;
  {
    std::ofstream goals(dir + "/goals.csv");
    goals << "goal_az_deg,goal_el_deg\n";
    for (int i = 0; i < kGoals; ++i)
      goals << -25.0 + 50.0 * ((i * 37) % kGoals) / (kGoals - 1.0) << "," << -20.0 + 40.0 * ((i * 17) % kGoals) / (kGoals - 1.0) << "\n";
  }
  for (int workers : {1, 2}) {
    auto srv = server(dir, domain + workers, workers, surrogate);
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::unique_ptr<Process>> clients;
    for (int c = 0; c < 3; ++c) {
      const std::string out = dir + "/out" + std::to_string(workers) + "_" + std::to_string(c);
      std::filesystem::remove_all(out);
      clients.push_back(std::make_unique<Process>(
          std::vector<std::string>{EYEPLANT_BIN, "batch", "--goals", dir + "/goals.csv", "--out", out, "--durations", "51,90,129",
                                   "--domain", std::to_string(domain + workers), "--dds-config", EYEPLANT_DDS_CONFIG, "--in-flight", "8"},
          out + ".log"));
    }
    int failed = 0;
    double planning = 0.0;  // the longest client's time to its last reply (its analysis and figures come after)
    for (auto& c : clients) {
      failed += c->wait(std::chrono::seconds(600)) != 0;
      std::smatch m;
      const std::string out = c->output();
      if (std::regex_search(out, m, std::regex("planned in ([0-9.]+) s"))) planning = std::max(planning, std::stod(m[1].str()));
    }
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%d worker(s), 3 clients x %d nonlinear plans (3 durations each): %.1f plans/s (last reply after %.2f s; "
                "%.2f s with the clients' analyses; %d client(s) failed)\n",
                workers, kGoals, 3.0 * kGoals / planning, planning, total, failed);
  }
  return 0;
}
