// The server under a hostile soak (issue 20), printed, not pass/fail: 100 000 randomized requests of every field
// (tests/integration/request_fuzzer) from one participant of its own, in rounds of 1000, each round answered
// before the next; the server's resident memory after every 10 000, and a good plan's round trip at the end.
// Run: build/bin/eyeplant_bench_hostile [--requests N]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <string>

#include "eyeplant/remote/remote_client.hpp"
#include "process.hpp"
#include "raw_participant.hpp"
#include "request_fuzzer.hpp"

using namespace eyeplant;

namespace {
std::size_t rss_kb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  while (in >> key)
    if (key == "VmRSS:") {
      std::size_t kb = 0;
      in >> kb;
      return kb;
    }
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  long total = 100000;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--requests") == 0) total = std::stol(argv[i + 1]);
  const std::string dir = test::test_dir("bench_hostile");
  setenv("XDG_CACHE_HOME", (dir + "/cache").c_str(), 1);
  const int domain = 150;
  test::Process server({EYEPLANT_SERVER_BIN, "--id", "soak", "--surrogate", EYEPLANT_TEST_SURROGATE, "--domain",
                        std::to_string(domain), "--dds-config", EYEPLANT_DDS_CONFIG},
                       dir + "/server.log");
  if (!test::eventually([&] { return server.output().find("ready in domain") != std::string::npos; },
                        std::chrono::seconds(120))) {
    std::fprintf(stderr, "the server did not start: %s\n", server.output().c_str());
    return 1;
  }
  test::RawParticipant fuzz(domain, EYEPLANT_DDS_CONFIG, "soak");
  fuzz.wait_matched();
  const std::uint64_t me = 7;
  test::RequestFuzzer fuzzer(1, me);
  std::printf(
      "hostile soak: %ld randomized requests in rounds of 1000 (2 workers)\n  requests   server RSS (MB)   answered   "
      "wall (s)\n",
      total);
  const auto t0 = std::chrono::steady_clock::now();
  std::printf("  %8d   %15.1f   %8d   %8.1f\n", 0, static_cast<double>(rss_kb(server.pid())) / 1024, 0, 0.0);
  long answered = 0;
  for (long done = 0; done < total;) {
    std::set<std::int64_t> plans;
    std::size_t steps = 0;
    const long round = std::min<long>(1000, total - done);
    for (long i = 0; i < round; ++i) {
      const std::int64_t seq = done + i + 1;
      if (fuzzer.write_one(fuzz, seq))
        plans.insert(seq);
      else
        ++steps;
    }
    std::size_t got_plans = 0, got_steps = 0;
    fuzz.take_plan_replies(
        me, [&](const wire::PlanReplyMsg&) { return ++got_plans == plans.size(); }, std::chrono::seconds(120));
    fuzz.take_step_replies([&](const wire::StepAnswer&) { return ++got_steps == steps; }, std::chrono::seconds(60));
    answered += static_cast<long>(got_plans + got_steps);
    done += round;
    if (done % 10000 == 0 || done == total)
      std::printf("  %8ld   %15.1f   %8ld   %8.1f\n", done, static_cast<double>(rss_kb(server.pid())) / 1024, answered,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    std::fflush(stdout);
  }
  client::RemoteOptions o;
  o.domain = domain;
  o.dds_config = EYEPLANT_DDS_CONFIG;
  client::RemoteClient good(o);
  good.wait_for_servers();
  PlanRequest r;
  r.goal = rvec_from_az_el_deg(10.0, 5.0);
  r.durations_ms = {70};
  const auto a = std::chrono::steady_clock::now();
  bool ok = false;
  good.plan_all({r}, "linear", 1, [&](const client::RemotePlan& p) { ok = p.saccade.ok(); });
  std::printf("  a good linear plan afterwards: %s in %.1f ms; server %s\n", ok ? "ok" : "FAILED",
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count(),
              server.running() ? "still running" : "GONE");
  return ok && server.running() ? 0 : 1;
}
