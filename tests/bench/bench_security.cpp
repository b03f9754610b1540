// Plain against secure DDS (printed figures): the time a new client takes to discover a server, and the round
// trip of a linear plan, on the loopback configuration and on deploy/security/make-pki.sh's (authenticated,
// access-controlled, discovery and liveliness encrypted, data encrypted).
//   build/bin/eyeplant_bench_security [--plans 50]
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "eyeplant/remote/remote_client.hpp"
#include "process.hpp"

using namespace eyeplant;
using Clock = std::chrono::steady_clock;

namespace {
double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

void measure(const std::string& name, const std::string& dir, int domain, const std::string& server_cfg,
             const std::string& client_cfg, int plans) {
  test::Process server({EYEPLANT_SERVER_BIN, "--id", name, "--workers", "1", "--surrogate", EYEPLANT_TEST_SURROGATE,
                        "--domain", std::to_string(domain), "--dds-config", server_cfg},
                       dir + "/" + name + "-server.log");
  test::eventually([&] { return server.output().find("ready in domain") != std::string::npos; },
                   std::chrono::seconds(120));
  client::RemoteOptions o;
  o.domain = static_cast<dds_domainid_t>(domain);
  o.dds_config = client_cfg;
  const auto t0 = Clock::now();
  client::RemoteClient c(o);
  c.wait_for_servers();
  const double discovery = ms(Clock::now() - t0);
  std::vector<double> rtt;
  PlanRequest req;
  req.goal = rvec_from_az_el_deg(10.0, 5.0);
  for (int i = 0; i < plans; ++i) {
    const auto t = Clock::now();
    c.plan_all({req}, "linear", 1, [](const client::RemotePlan&) {});
    rtt.push_back(ms(Clock::now() - t));
  }
  std::sort(rtt.begin(), rtt.end());
  std::printf("%-7s discovery %7.1f ms   linear plan round trip p50 %6.2f ms  p99 %6.2f ms  (%d plans)\n", name.c_str(),
              discovery, rtt[rtt.size() / 2], rtt[std::min(rtt.size() - 1, rtt.size() * 99 / 100)], plans);
  server.signal(SIGTERM);
  server.wait(std::chrono::seconds(20));
}
}  // namespace

int main(int argc, char** argv) {
  int plans = 50;
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--plans") && i + 1 < argc) plans = std::atoi(argv[++i]);
  const std::string dir = test::test_dir("bench_security");
  setenv("XDG_CACHE_HOME", (dir + "/cache").c_str(), 1);
  const std::string pki = dir + "/pki";
  if (std::system(
          (std::string(EYEPLANT_SOURCE_DIR) + "/deploy/security/make-pki.sh " + pki + " > /dev/null").c_str()) != 0) {
    std::fprintf(stderr, "make-pki.sh failed\n");
    return 1;
  }
  measure("plain", dir, 145, EYEPLANT_DDS_CONFIG, EYEPLANT_DDS_CONFIG, plans);
  measure("secure", dir, 146, pki + "/server.xml", pki + "/batch.xml", plans);
  return 0;
}
