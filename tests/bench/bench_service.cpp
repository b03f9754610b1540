// The DDS service's figures (issue 6), printed, not pass/fail:
//  - step round trip through a server (one 1 ms physics step per request), p50 and p99, in five rounds that
//    alternate with Cyclone's own ddsperf ping-pong on the same configuration, and their ratio;
//  - plans per second with 1 and 2 workers, with 3 light clients and with 3 batch client processes at once.
// Run: build/bin/eyeplant_bench_service [--surrogate FILE]   (default: the plant's cached surrogate)
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <thread>

#include "common/rotation.hpp"
#include "process.hpp"
#include "remote/remote_client.hpp"

using namespace eyeplant;
using eyeplant::test::Process;

namespace {
double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5)];
}

// utime + stime of a process, from /proc/PID/stat
double cpu_seconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::istringstream fields(stat.substr(stat.rfind(')') + 2));  // after "pid (comm) "
  std::string f;
  double ticks = 0.0;
  for (int i = 3; i <= 15 && fields >> f; ++i)
    if (i >= 14) ticks += std::stod(f);  // fields 14 and 15
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

struct RoundTrip {
  double p50, p99;
};

// ddsperf ping-pong on the same DDS configuration (another domain), `mode` "listener" or "waitset" on the ping
// side, samples of `size` bytes (ddsperf's default is 12).
std::optional<RoundTrip> ddsperf(const std::string& dir, const std::string& mode, int seconds, int size = 12) {
  setenv("CYCLONEDDS_URI", "file://" EYEPLANT_DDS_CONFIG, 1);
  Process pong({"/usr/bin/ddsperf", "-i", "201", "-D", std::to_string(seconds + 3), "pong"}, dir + "/pong.log");
  const auto [rc, out] = test::run(
      {"/usr/bin/ddsperf", "-i", "201", "-D", std::to_string(seconds), "ping", "size", std::to_string(size), mode},
      dir + "/ping.log");
  unsetenv("CYCLONEDDS_URI");
  std::string last;
  std::istringstream lines(out);
  for (std::string l; std::getline(lines, l);)
    if (l.find(" 50% ") != std::string::npos) last = l;
  std::smatch m;
  if (rc != 0 || !std::regex_search(last, m, std::regex("50% ([0-9.]+)us 90% [0-9.]+us 99% ([0-9.]+)us")))
    return std::nullopt;
  return RoundTrip{std::stod(m[1].str()), std::stod(m[2].str())};
}

std::unique_ptr<Process> server(const std::string& dir, int domain, int workers, const std::string& surrogate) {
  std::vector<std::string> argv = {EYEPLANT_SERVER_BIN,
                                   "--domain",
                                   std::to_string(domain),
                                   "--dds-config",
                                   EYEPLANT_DDS_CONFIG,
                                   "--workers",
                                   std::to_string(workers),
                                   "--id",
                                   "bench" + std::to_string(workers)};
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
      std::printf(
          "reference: ddsperf ping-pong with one hand-over on the ping side (waitset mode): p50 %.1f us, p99 %.1f us\n",
          waitset->p50, waitset->p99);
    // a step request travels in a 204-byte UDP packet and its reply in 368 (strace), ddsperf's 12-byte samples in
    // 104: 200-byte samples carry as many bytes per round trip as a step
    const std::optional<RoundTrip> sized = ddsperf(dir, "listener", 3, 200);
    if (sized)
      std::printf(
          "reference: ddsperf ping-pong with 200-byte samples (a step's bytes per round trip), listener mode: p50 %.1f "
          "us, "
          "p99 %.1f us\n",
          sized->p50, sized->p99);
    auto srv = server(dir, domain, 1, surrogate);
    client::RemoteOptions o;
    o.domain = domain;
    o.dds_config = EYEPLANT_DDS_CONFIG;
    client::RemoteClient c(o);
    c.wait_for_servers();
    const std::string id = c.live_servers().front();
    const wire::StepAnswer first = c.step(id, 0, false, Vec3::Zero(), {Vec6::Constant(2.0)});
    std::vector<double> all, ratios;
    for (int round = 1; round <= 5; ++round) {
      const std::optional<RoundTrip> transport = ddsperf(dir, "listener", 2);
      std::vector<double> us;
      for (int i = 0; i < 2000; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        const wire::StepAnswer r = c.step(id, first.session, false, Vec3::Zero(), {Vec6::Constant(2.0)});
        us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
        if (r.status != wire::ReplyStatus::Ok) std::printf("step failed: %s\n", r.message.c_str());
      }
      all.insert(all.end(), us.begin(), us.end());
      const double p50 = percentile(us, 0.5);
      if (transport) {
        ratios.push_back(p50 / transport->p50);
        std::printf(
            "round %d: ddsperf ping-pong (12-byte samples, listener mode) p50 %.1f us, p99 %.1f us; step round trip "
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
      std::printf(
          "step round trip / ddsperf round trip: median %.2f, best %.2f, worst %.2f over %zu rounds (goal: at most "
          "2)\n",
          percentile(ratios, 0.5), *std::min_element(ratios.begin(), ratios.end()),
          *std::max_element(ratios.begin(), ratios.end()), ratios.size());
  }
  // Throughput with 1 and 2 workers: three rounds that alternate the two servers, each round with 3 light
  // clients (threads of this process that only count the replies) and then 3 `eyeplant batch` processes (which
  // also write every trajectory). kGoals nonlinear plans per client, 3 durations each. The server's CPU time per
  // plan tells whether the server or the rest of the machine (2 cores shared with the clients) is the limit.
  constexpr int kGoals = 240;
  std::vector<PlanRequest> requests;
  {
    std::ofstream goals(dir + "/goals.csv");
    goals << "goal_az_deg,goal_el_deg\n";
    for (int i = 0; i < kGoals; ++i) {
      const double az = -25.0 + 50.0 * ((i * 37) % kGoals) / (kGoals - 1.0),
                   el = -20.0 + 40.0 * ((i * 17) % kGoals) / (kGoals - 1.0);
      goals << az << "," << el << "\n";
      PlanRequest r;
      r.goal = rvec_from_az_el_deg(az, el);
      r.durations_ms = {51, 90, 129};
      requests.push_back(r);
    }
  }
  std::map<int, std::unique_ptr<Process>> servers;
  std::map<int, std::vector<std::unique_ptr<client::RemoteClient>>> light;
  for (int workers : {1, 2}) {
    servers[workers] = server(dir, domain + workers, workers, surrogate);
    client::RemoteOptions o;
    o.domain = domain + workers;
    o.dds_config = EYEPLANT_DDS_CONFIG;
    for (int c = 0; c < 3; ++c) {
      light[workers].push_back(std::make_unique<client::RemoteClient>(o));
      light[workers].back()->wait_for_servers();
    }
  }
  std::map<std::pair<int, bool>, std::vector<double>> rate, cpu_ms;  // (workers, batch clients) -> per round
  int lost = 0, failed = 0;
  for (int round = 1; round <= 3; ++round)
    for (int workers : {1, 2})
      for (const bool batch : {false, true}) {
        const double cpu0 = cpu_seconds(servers[workers]->pid());
        const auto t0 = std::chrono::steady_clock::now();
        double planning = 0.0;  // until the last reply (a batch client's analysis and figures come after)
        if (!batch) {
          std::vector<std::thread> threads;
          std::vector<std::size_t> answers(3);
          for (int c = 0; c < 3; ++c)
            threads.emplace_back([&, c] {
              std::vector<int> seen(requests.size());
              light[workers][static_cast<std::size_t>(c)]->plan_all(
                  requests, "narx", 8, [&](const client::RemotePlan& p) { ++seen[p.index]; });
              answers[static_cast<std::size_t>(c)] = static_cast<std::size_t>(std::count(seen.begin(), seen.end(), 1));
            });
          for (auto& t : threads) t.join();
          planning = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          for (const std::size_t n : answers) lost += static_cast<int>(requests.size() - n);
        } else {
          std::vector<std::unique_ptr<Process>> clients;
          for (int c = 0; c < 3; ++c) {
            const std::string out = dir + "/out" + std::to_string(workers) + "_" + std::to_string(c);
            std::filesystem::remove_all(out);
            clients.push_back(std::make_unique<Process>(
                std::vector<std::string>{EYEPLANT_BIN, "batch", "--goals", dir + "/goals.csv", "--out", out,
                                         "--durations", "51,90,129", "--domain", std::to_string(domain + workers),
                                         "--dds-config", EYEPLANT_DDS_CONFIG, "--in-flight", "8"},
                out + ".log"));
          }
          for (auto& c : clients) {
            failed += c->wait(std::chrono::seconds(600)) != 0;
            std::smatch m;
            const std::string out = c->output();
            if (std::regex_search(out, m, std::regex("planned in ([0-9.]+) s")))
              planning = std::max(planning, std::stod(m[1].str()));
          }
        }
        const double plans = 3.0 * kGoals;
        rate[{workers, batch}].push_back(plans / planning);
        cpu_ms[{workers, batch}].push_back(1e3 * (cpu_seconds(servers[workers]->pid()) - cpu0) / plans);
      }
  for (const bool batch : {false, true})
    for (int workers : {1, 2})
      std::printf(
          "%d worker(s), 3 %s x %d nonlinear plans (3 durations each): %.0f plans/s median of 3 rounds (%.0f-%.0f), "
          "server CPU %.2f ms per plan\n",
          workers, batch ? "batch client processes" : "light clients", kGoals, percentile(rate[{workers, batch}], 0.5),
          *std::min_element(rate[{workers, batch}].begin(), rate[{workers, batch}].end()),
          *std::max_element(rate[{workers, batch}].begin(), rate[{workers, batch}].end()),
          percentile(cpu_ms[{workers, batch}], 0.5));
  std::printf("plans not answered exactly once: %d; batch clients failed: %d\n", lost, failed);
  return 0;
}
