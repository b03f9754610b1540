#include "service_env.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <random>

namespace eyeplant::test {

ServiceEnv::ServiceEnv(const std::string& name, int d) : dir(test_dir(name)), domain(d) {
  setenv("XDG_CACHE_HOME", (dir + "/cache").c_str(), 1);  // the servers' equilibrium map lands here
}

std::vector<std::string> ServiceEnv::dds() const {
  return {"--domain", std::to_string(domain), "--dds-config", EYEPLANT_DDS_CONFIG};
}

std::unique_ptr<Process> ServiceEnv::server(const std::string& id, int workers, std::vector<std::string> extra) const {
  std::vector<std::string> argv = {
      EYEPLANT_SERVER_BIN, "--id", id, "--workers", std::to_string(workers), "--surrogate", EYEPLANT_TEST_SURROGATE};
  argv.insert(argv.end(), extra.begin(), extra.end());
  for (const auto& a : dds()) argv.push_back(a);
  auto p = std::make_unique<Process>(argv, dir + "/" + id + "-" + std::to_string(++starts_) + ".log");
  const bool ready =
      eventually([&] { return p->output().find("ready in domain") != std::string::npos || !p->running(); },
                 std::chrono::seconds(60));
  EXPECT_TRUE(ready && p->running()) << p->output();
  return p;
}

client::RemoteOptions ServiceEnv::remote() const {
  client::RemoteOptions o;
  o.domain = static_cast<dds_domainid_t>(domain);
  o.dds_config = EYEPLANT_DDS_CONFIG;
  return o;
}

std::vector<std::string> ServiceEnv::client(std::vector<std::string> args) const {
  args.insert(args.begin(), EYEPLANT_BIN);
  for (const auto& a : dds()) args.push_back(a);
  return args;
}

std::string goals_file(const std::string& dir, int n, unsigned seed) {
  const std::string path = dir + "/goals.csv";
  std::ofstream f(path);
  f << "goal_az_deg,goal_el_deg\n";
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> az(-25.0, 25.0), el(-20.0, 20.0);
  for (int i = 0; i < n; ++i) f << az(rng) << "," << el(rng) << "\n";
  return path;
}

}  // namespace eyeplant::test
