// DDS Security as deploy/security/make-pki.sh sets it up: a server and clients as separate processes over
// loopback, each with its role's identity and permissions; participants without a valid identity or without
// the permission get nothing, and say so in a sentence, while authorized ones carry on.
#include <gtest/gtest.h>
#include <signal.h>

#include <cstdlib>

#include "process.hpp"

using eyeplant::test::Process;

namespace {
struct Pki {
  std::string dir;
  explicit Pki(const std::string& d) : dir(d + "/pki") {
    const std::string cmd = std::string(EYEPLANT_SOURCE_DIR) + "/deploy/security/make-pki.sh " + dir +
                            " --test-identities > " + d + "/pki.log 2>&1";
    if (std::system(cmd.c_str()) != 0) throw std::runtime_error("make-pki.sh failed; see " + d + "/pki.log");
  }
  std::string config(const std::string& role) const { return dir + "/" + role + ".xml"; }
};

std::pair<int, std::string> run_client(const std::string& dir, int domain, const std::string& config,
                                       std::vector<std::string> args, const std::string& log) {
  args.insert(args.begin(), EYEPLANT_BIN);
  for (const std::string& a : {std::string("--domain"), std::to_string(domain), std::string("--dds-config"), config})
    args.push_back(a);
  return eyeplant::test::run(args, dir + "/" + log + ".log", std::chrono::seconds(60));
}

std::vector<std::string> plan_args() {
  return {"plan", "--remote", "--planner", "linear", "--goal-deg", "10,5", "--discovery-timeout-s", "4"};
}
}  // namespace

TEST(Security, OnlyAuthorizedParticipantsPlanAndTheServerCarriesOn) {
  const std::string dir = eyeplant::test::test_dir("security");
  const int domain = 131;
  setenv("XDG_CACHE_HOME", (dir + "/cache").c_str(), 1);
  const Pki pki(dir);
  Process server({EYEPLANT_SERVER_BIN, "--id", "secure1", "--workers", "1", "--surrogate", EYEPLANT_TEST_SURROGATE,
                  "--domain", std::to_string(domain), "--dds-config", pki.config("server")},
                 dir + "/server.log");
  ASSERT_TRUE(eyeplant::test::eventually(
      [&] { return server.output().find("ready in domain") != std::string::npos || !server.running(); },
      std::chrono::seconds(60)))
      << server.output();

  auto [ok, out] = run_client(dir, domain, pki.config("batch"), plan_args(), "batch1");
  ASSERT_EQ(ok, 0) << out;
  EXPECT_NE(out.find("linear plan from"), std::string::npos) << out;

  // no security at all: the server is not even discovered
  auto [plain, plain_out] = run_client(dir, domain, EYEPLANT_DDS_CONFIG, plan_args(), "plain");
  EXPECT_NE(plain, 0);
  EXPECT_NE(plain_out.find("no eyeplant server answered"), std::string::npos) << plain_out;
  // a certificate from another CA: the handshake fails both ways
  auto [rogue, rogue_out] = run_client(dir, domain, pki.config("rogue"), plan_args(), "rogue");
  EXPECT_NE(rogue, 0);
  EXPECT_NE(rogue_out.find("no eyeplant server answered"), std::string::npos) << rogue_out;
  // an expired certificate: refused before it can speak
  auto [expired, expired_out] = run_client(dir, domain, pki.config("expired"), plan_args(), "expired");
  EXPECT_NE(expired, 0);
  EXPECT_NE(expired_out.find("certificate that is expired"), std::string::npos) << expired_out;
  // authenticated, but the monitor may not write plan requests, nor a batch client the robot streams
  auto [monitor, monitor_out] = run_client(dir, domain, pki.config("monitor"), plan_args(), "monitor");
  EXPECT_NE(monitor, 0);
  EXPECT_NE(monitor_out.find("Not Allowed By Security"), std::string::npos) << monitor_out;
  EXPECT_NE(monitor_out.find("rq/eyeplant/planRequest"), std::string::npos) << monitor_out;
  auto [robot, robot_out] = run_client(dir, domain, pki.config("batch"),
                                       {"execute", "--goal-deg", "5,5", "--discovery-timeout-s", "4"}, "batch_robot");
  EXPECT_NE(robot, 0);
  EXPECT_NE(robot_out.find("rt/eyeplant/robot/"), std::string::npos) << robot_out;
  EXPECT_NE(robot_out.find("Not Allowed By Security"), std::string::npos) << robot_out;
  // ... but the monitor reads the status
  auto [status, status_out] =
      run_client(dir, domain, pki.config("monitor"), {"status", "--wait-s", "2"}, "monitor_status");
  EXPECT_EQ(status, 0) << status_out;
  EXPECT_NE(status_out.find("server secure1"), std::string::npos) << status_out;

  // the authorized ones carry on, the server never fell over
  auto [again, again_out] = run_client(dir, domain, pki.config("executor"), plan_args(), "executor");
  EXPECT_EQ(again, 0) << again_out;
  EXPECT_TRUE(server.running()) << server.output();
  server.signal(SIGTERM);
  EXPECT_EQ(server.wait(std::chrono::seconds(20)), 0) << server.output();
}
