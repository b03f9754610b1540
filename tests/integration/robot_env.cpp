#include "robot_env.hpp"

#include <gtest/gtest.h>

namespace eyeplant::test {

std::vector<std::string> dds(int domain) {
  return {"--domain", std::to_string(domain), "--dds-config", EYEPLANT_DDS_CONFIG};
}

std::unique_ptr<Process> start(std::vector<std::string> argv, int domain, const std::string& log,
                               const std::string& ready) {
  for (const auto& a : dds(domain)) argv.push_back(a);
  auto p = start_until(argv, log, ready);
  EXPECT_TRUE(p->running() && p->output().find(ready) != std::string::npos) << p->output();
  return p;
}

std::unique_ptr<Process> start_bridge(const std::string& dir, int domain, const std::vector<std::string>& extra) {
  std::vector<std::string> argv = {EYEPLANT_BRIDGE_BIN};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return start(argv, domain, dir + "/bridge.log", "hold at the pretension");
}

}  // namespace eyeplant::test
