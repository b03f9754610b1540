// The DDS service's figures (issue 6), printed, not pass/fail:
//  - step round trip through a server (one 1 ms physics step per request), p50 and p99, in five rounds that
//    alternate with Cyclone's own ddsperf ping-pong on the same configuration, and their ratio;
//  - plans per second with 1 and 2 workers, with 3 light clients and with 3 batch client processes at once (a batch's
//    rate until its last reply, and its whole run with the analysis, files and figures that follow);
//  - the same with 2 workers at the planner's own durations (its duration search, where a plan atlas applies), cold
//    and with the narx plan atlas, each server on a plant cache of its own (a copy of the plant's, with and without
//    the atlas, built there first by `eyeplant atlas`).
// Run: build/bin/eyeplant_bench_service [--surrogate FILE] [--domain D]   (default: the plant's cached surrogate;
// DDS domains D to D+4, default 201)
#include <signal.h>
#include <sys/resource.h>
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

#include "eyeplant/common/rotation.hpp"
#include "eyeplant/plant/cache.hpp"
#include "eyeplant/plant/plant_params.hpp"
#include "eyeplant/remote/remote_client.hpp"
#include "process.hpp"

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
std::optional<RoundTrip> ddsperf(const std::string& dir, int domain, const std::string& mode, int seconds,
                                 int size = 12) {
  setenv("CYCLONEDDS_URI", "file://" EYEPLANT_DDS_CONFIG, 1);
  const std::string id = std::to_string(domain);
  Process pong({"/usr/bin/ddsperf", "-i", id, "-D", std::to_string(seconds + 3), "pong"}, dir + "/pong.log");
  const auto [rc, out] = test::run(
      {"/usr/bin/ddsperf", "-i", id, "-D", std::to_string(seconds), "ping", "size", std::to_string(size), mode},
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

std::unique_ptr<Process> server(const std::string& dir, int domain, int workers, const std::string& surrogate,
                                const std::string& id = "") {
  std::vector<std::string> argv = {EYEPLANT_SERVER_BIN,
                                   "--domain",
                                   std::to_string(domain),
                                   "--dds-config",
                                   EYEPLANT_DDS_CONFIG,
                                   "--workers",
                                   std::to_string(workers),
                                   "--id",
                                   id.empty() ? "bench" + std::to_string(workers) : id};
  const std::string log = dir + "/server-" + argv.back() + ".log";
  if (!surrogate.empty()) argv.insert(argv.end(), {"--surrogate", surrogate});
  auto p = std::make_unique<Process>(argv, log);
  test::eventually([&] { return p->output().find("ready in domain") != std::string::npos; }, std::chrono::seconds(600));
  return p;
}

// One round of plans from 3 light clients (threads of this process that only count the replies): plans per second.
double light_round(std::vector<std::unique_ptr<client::RemoteClient>>& clients,
                   const std::vector<PlanRequest>& requests, int& lost) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::thread> threads;
  std::vector<std::size_t> answers(clients.size());
  for (std::size_t c = 0; c < clients.size(); ++c)
    threads.emplace_back([&, c] {
      std::vector<int> seen(requests.size());
      clients[c]->plan_all(requests, "narx", 8, [&](const client::RemotePlan& p) { ++seen[p.index]; });
      answers[c] = static_cast<std::size_t>(std::count(seen.begin(), seen.end(), 1));
    });
  for (auto& t : threads) t.join();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const std::size_t n : answers) lost += static_cast<int>(requests.size() - n);
  return static_cast<double>(clients.size() * requests.size()) / s;
}

struct BatchRates {
  double planning, whole;  // plans per second: until the last reply of the slowest; until the last process ended
  double cpu_ms;           // the batch processes' CPU time per plan, their gnuplot included (not the load's)
};

// CPU seconds of this process's children that have ended and been waited for (theirs included).
double children_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// One round of 3 `eyeplant batch` processes at once on the goals file (which also write every trajectory, then
// analyse and draw the run).
BatchRates batch_round(const std::string& dir, const std::string& tag, int domain, const std::string& goals,
                       std::size_t n_goals, const std::vector<std::string>& options, int& failed) {
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = children_cpu_seconds();
  std::vector<std::unique_ptr<Process>> clients;
  for (int c = 0; c < 3; ++c) {
    const std::string out = dir + "/out" + tag + "_" + std::to_string(c);
    std::filesystem::remove_all(out);
    std::vector<std::string> argv = {
        EYEPLANT_BIN,           "batch",        "--goals",           goals,         "--out", out, "--domain",
        std::to_string(domain), "--dds-config", EYEPLANT_DDS_CONFIG, "--in-flight", "8"};
    argv.insert(argv.end(), options.begin(), options.end());
    clients.push_back(std::make_unique<Process>(argv, out + ".log"));
  }
  double planning = 0.0;
  for (auto& c : clients) {
    failed += c->wait(std::chrono::seconds(600)) != 0;
    std::smatch m;
    const std::string out = c->output();
    if (std::regex_search(out, m, std::regex("planned in ([0-9.]+) s")))
      planning = std::max(planning, std::stod(m[1].str()));
  }
  const double whole = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
               plans = 3.0 * static_cast<double>(n_goals);
  return {plans / planning, plans / whole, 1e3 * (children_cpu_seconds() - cpu0) / plans};
}

std::string rates(const std::vector<double>& v) {
  char s[96];
  std::snprintf(s, sizeof s, "%.0f plans/s median of %zu rounds (%.0f-%.0f)", percentile(v, 0.5), v.size(),
                *std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end()));
  return s;
}

// A plant cache of its own under `root` (XDG_CACHE_HOME's layout): a copy of this machine's folder of the seeds' plant,
// without its plan atlases, so that a server started on it plans cold until an atlas is built there.
void copy_cache_without_atlases(const std::filesystem::path& root) {
  namespace fs = std::filesystem;
  const fs::path from = plant_cache_dir(default_plant_params()), to = root / "eyeplant" / from.filename();
  fs::remove_all(root);
  fs::create_directories(to);
  for (const auto& e : fs::directory_iterator(from))
    if (e.is_regular_file() && e.path().filename().string().rfind("atlas-", 0) != 0)
      fs::copy_file(e.path(), to / e.path().filename());
}
}  // namespace

int main(int argc, char** argv) {
  std::string surrogate;
  int domain = 201;  // ddsperf; the servers D+1 to D+4
  for (int a = 1; a + 1 < argc; a += 2)
    if (std::strcmp(argv[a], "--surrogate") == 0)
      surrogate = argv[a + 1];
    else if (std::strcmp(argv[a], "--domain") == 0)
      domain = std::stoi(argv[a + 1]);
  const std::string dir = test::test_dir("bench_service");
  // The step round trip against ddsperf ping-pong, in rounds that alternate the two: the round trip on this
  // 2-vCPU guest moves between two levels with where the kernel places the four threads, so one ratio from one
  // pair of measurements says little. Each round prints its own ratio; the summary gives the median.
  {
    const std::optional<RoundTrip> waitset = ddsperf(dir, domain, "waitset", 3);
    if (waitset)
      std::printf(
          "reference: ddsperf ping-pong with one hand-over on the ping side (waitset mode): p50 %.1f us, p99 %.1f us\n",
          waitset->p50, waitset->p99);
    // a step request travels in a 204-byte UDP packet and its reply in 368 (strace), ddsperf's 12-byte samples in
    // 104: 200-byte samples carry as many bytes per round trip as a step
    const std::optional<RoundTrip> sized = ddsperf(dir, domain, "listener", 3, 200);
    if (sized)
      std::printf(
          "reference: ddsperf ping-pong with 200-byte samples (a step's bytes per round trip), listener mode: p50 %.1f "
          "us, "
          "p99 %.1f us\n",
          sized->p50, sized->p99);
    auto srv = server(dir, domain + 1, 1, surrogate, "bench-step");
    client::RemoteOptions o;
    o.domain = domain + 1;
    o.dds_config = EYEPLANT_DDS_CONFIG;
    client::RemoteClient c(o);
    c.wait_for_servers();
    const std::string id = c.live_servers().front();
    const wire::StepAnswer first = c.step(id, 0, false, Vec3::Zero(), {Vec6::Constant(2.0)});
    std::vector<double> all, ratios;
    for (int round = 1; round <= 5; ++round) {
      const std::optional<RoundTrip> transport = ddsperf(dir, domain, "listener", 2);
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
  // clients and then 3 `eyeplant batch` processes. kGoals nonlinear plans per client, 3 durations each. The
  // server's CPU time per plan tells whether the server or the rest of the machine (2 cores shared with the clients)
  // is the limit.
  constexpr int kGoals = 240;
  const std::string goals = dir + "/goals.csv";
  std::vector<PlanRequest> requests, searched;  // at 3 named durations; at the planner's own (the atlas' case)
  {
    std::ofstream out(goals);
    out << "goal_az_deg,goal_el_deg\n";
    for (int i = 0; i < kGoals; ++i) {
      const double az = -25.0 + 50.0 * ((i * 37) % kGoals) / (kGoals - 1.0),
                   el = -20.0 + 40.0 * ((i * 17) % kGoals) / (kGoals - 1.0);
      out << az << "," << el << "\n";
      PlanRequest r;
      r.goal = rvec_from_az_el_deg(az, el);
      searched.push_back(r);
      r.durations_ms = {51, 90, 129};
      requests.push_back(r);
    }
  }
  const std::vector<std::string> named = {"--durations", "51,90,129"};
  auto light_clients = [](int d) {
    std::vector<std::unique_ptr<client::RemoteClient>> clients;
    client::RemoteOptions o;
    o.domain = d;
    o.dds_config = EYEPLANT_DDS_CONFIG;
    for (int c = 0; c < 3; ++c) {
      clients.push_back(std::make_unique<client::RemoteClient>(o));
      clients.back()->wait_for_servers();
    }
    return clients;
  };
  int lost = 0, failed = 0;
  {
    std::map<int, std::unique_ptr<Process>> servers;
    std::map<int, std::vector<std::unique_ptr<client::RemoteClient>>> light;
    for (int workers : {1, 2}) {
      servers[workers] = server(dir, domain + 1 + workers, workers, surrogate);
      light[workers] = light_clients(domain + 1 + workers);
    }
    std::map<std::pair<int, bool>, std::vector<double>> rate, cpu_ms;  // (workers, batch clients) -> per round
    std::map<int, std::vector<double>> whole, client_ms;    // workers -> batches' whole runs, their CPU per plan
    std::map<std::string, std::vector<double>> whole_with;  // --figures png, none -> 2 workers' batches' whole runs
    for (int round = 1; round <= 3; ++round)
      for (int workers : {1, 2})
        for (const bool batch : {false, true}) {
          const double cpu0 = cpu_seconds(servers[workers]->pid());
          if (batch) {
            const BatchRates r =
                batch_round(dir, std::to_string(workers), domain + 1 + workers, goals, requests.size(), named, failed);
            rate[{workers, true}].push_back(r.planning);
            whole[workers].push_back(r.whole);
            client_ms[workers].push_back(r.cpu_ms);
            if (workers == 2)  // the same batches with fewer figures (--figures png, none)
              for (const std::string figures : {"png", "none"}) {
                std::vector<std::string> options = named;
                options.insert(options.end(), {"--figures", figures});
                whole_with[figures].push_back(
                    batch_round(dir, figures, domain + 3, goals, requests.size(), options, failed).whole);
              }
          } else {
            rate[{workers, false}].push_back(light_round(light[workers], requests, lost));
          }
          cpu_ms[{workers, batch}].push_back(1e3 * (cpu_seconds(servers[workers]->pid()) - cpu0) /
                                             (3.0 * static_cast<double>(requests.size())));
        }
    for (const bool batch : {false, true})
      for (int workers : {1, 2})
        std::printf("%d worker(s), 3 %s x %d nonlinear plans (3 durations each): %s%s, server CPU %.2f ms per plan\n",
                    workers, batch ? "batch client processes" : "light clients", kGoals,
                    rates(rate[{workers, batch}]).c_str(), batch ? " until the last reply" : "",
                    percentile(cpu_ms[{workers, batch}], 0.5));
    for (int workers : {1, 2})
      std::printf(
          "%d worker(s), 3 batch client processes, whole runs (analysis, files and figures included): %s; the batch "
          "processes' CPU %.2f ms per plan (their gnuplot included)\n",
          workers, rates(whole[workers]).c_str(), percentile(client_ms[workers], 0.5));
    for (const auto& [figures, v] : whole_with)
      std::printf(
          "2 workers, 3 batch client processes, whole runs with --figures %s: %s (%.2f of the light clients')\n",
          figures.c_str(), rates(v).c_str(), percentile(v, 0.5) / percentile(rate[{2, false}], 0.5));
    std::printf("2 workers: batch clients until the last reply / light clients: %.2f (goal: at least 0.5)\n",
                percentile(rate[{2, true}], 0.5) / percentile(rate[{2, false}], 0.5));
    std::printf("2 workers: batch clients' whole runs / light clients: %.2f (all figures)\n",
                percentile(whole[2], 0.5) / percentile(rate[{2, false}], 0.5));
  }
  // The plan atlas (issue 33): 2 workers at the planner's own durations, cold and with the narx atlas, in
  // alternating rounds. Each server has a plant cache of its own; the atlas is built in the second first.
  {
    const std::filesystem::path cold = dir + "/cache-cold", warm = dir + "/cache-atlas";
    copy_cache_without_atlases(cold);
    copy_cache_without_atlases(warm);
    setenv("XDG_CACHE_HOME", warm.c_str(), 1);
    std::vector<std::string> build = {EYEPLANT_BIN, "atlas", "--planner", "narx"};
    if (!surrogate.empty()) build.insert(build.end(), {"--surrogate", surrogate});
    const auto t0 = std::chrono::steady_clock::now();
    const auto [rc, said] = test::run(build, dir + "/atlas.log", std::chrono::seconds(900));
    if (rc != 0) std::printf("eyeplant atlas failed: %s\n", said.c_str());
    std::printf("narx plan atlas built by `eyeplant atlas --planner narx` in %.0f s\n",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    std::map<bool, std::unique_ptr<Process>> servers;
    std::map<bool, std::vector<std::unique_ptr<client::RemoteClient>>> light;
    for (const bool atlas : {false, true}) {
      setenv("XDG_CACHE_HOME", (atlas ? warm : cold).c_str(), 1);
      servers[atlas] = server(dir, domain + 3 + atlas, 2, surrogate, atlas ? "bench-atlas" : "bench-cold");
      light[atlas] = light_clients(domain + 3 + atlas);
    }
    unsetenv("XDG_CACHE_HOME");
    std::map<std::pair<bool, bool>, std::vector<double>> rate, whole;  // (atlas, batch clients) -> per round
    for (int round = 1; round <= 3; ++round)
      for (const bool atlas : {false, true}) {
        rate[{atlas, false}].push_back(light_round(light[atlas], searched, lost));
        const BatchRates r =
            batch_round(dir, atlas ? "atlas" : "cold", domain + 3 + atlas, goals, searched.size(), {}, failed);
        rate[{atlas, true}].push_back(r.planning);
        whole[{atlas, true}].push_back(r.whole);
      }
    for (const bool batch : {false, true})
      for (const bool atlas : {false, true})
        std::printf("2 workers %s, 3 %s x %d narx plans (its duration search): %s%s\n",
                    atlas ? "with the narx atlas" : "cold (no atlas)",
                    batch ? "batch client processes" : "light clients", kGoals, rates(rate[{atlas, batch}]).c_str(),
                    batch ? " until the last reply" : "");
    for (const bool atlas : {false, true})
      std::printf("2 workers %s, 3 batch client processes, whole runs: %s\n",
                  atlas ? "with the narx atlas" : "cold (no atlas)", rates(whole[{atlas, true}]).c_str());
    std::printf("with the atlas / cold: light clients %.2f, batch clients until the last reply %.2f, whole runs %.2f\n",
                percentile(rate[{true, false}], 0.5) / percentile(rate[{false, false}], 0.5),
                percentile(rate[{true, true}], 0.5) / percentile(rate[{false, true}], 0.5),
                percentile(whole[{true, true}], 0.5) / percentile(whole[{false, true}], 0.5));
    for (const auto& root : {cold, warm})  // what each server found: an atlas file in its cache or none
      for (const auto& e : std::filesystem::recursive_directory_iterator(root))
        if (e.path().filename().string().rfind("atlas-", 0) == 0 && e.path().extension() == ".json")
          std::printf("atlas in %s: %s, %.1f MB\n", root.filename().c_str(), e.path().filename().c_str(),
                      static_cast<double>(e.file_size()) / 1e6);
  }
  std::printf("plans not answered exactly once: %d; batch clients failed: %d\n", lost, failed);
  return 0;
}
