// Several hosts for real: network namespaces joined by veth links to a bridge stand for three machines, two
// servers and a batch client, on deploy/dds/multihost.xml (unicast peers, no multicast). Cutting one server's
// link mid-batch leaves every plan answered exactly once; with the link back, that server is used again.
// Needs root (ip netns); says so and skips without it.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <sstream>
#include <thread>

#include "process.hpp"

using eyeplant::test::Process;

namespace {
int sh(const std::string& cmd) { return std::system((cmd + " > /dev/null 2>&1").c_str()); }

// Three "hosts" h1..h3 (10.77.0.1..3 on eth0) and a switch namespace with a bridge; names unique per process.
struct Hosts {
  std::string tag = "ep" + std::to_string(getpid() % 100000);
  bool ok = false;
  std::string ns(int i) const {
    std::string s = tag;
    s += i == 0 ? std::string("sw") : std::string("h").append(std::to_string(i));
    return s;
  }
  Hosts() {
    if (geteuid() != 0 || sh("ip netns add " + ns(0)) != 0) return;
    bool good =
        sh("ip -n " + ns(0) + " link add br0 type bridge") == 0 && sh("ip -n " + ns(0) + " link set br0 up") == 0;
    for (int i = 1; i <= 3 && good; ++i) {
      const std::string h = ns(i), p = std::string("p").append(std::to_string(i));
      good = sh("ip netns add " + h) == 0 &&
             sh("ip link add eth0 netns " + h + " type veth peer name " + p + " netns " + ns(0)) == 0 &&
             sh("ip -n " + h + " addr add 10.77.0." + std::to_string(i) + "/24 dev eth0") == 0 &&
             sh("ip -n " + h + " link set eth0 up") == 0 && sh("ip -n " + h + " link set lo up") == 0 &&
             sh("ip -n " + ns(0) + " link set " + p + " master br0") == 0 &&
             sh("ip -n " + ns(0) + " link set " + p + " up") == 0;
    }
    ok = good;
  }
  ~Hosts() {
    for (int i = 0; i <= 3; ++i) sh("ip netns del " + ns(i));
  }
  void link(int i, bool up) const {
    std::string cmd = "ip -n ";
    cmd.append(ns(0)).append(" link set p").append(std::to_string(i)).append(up ? " up" : " down");
    sh(cmd);
  }
  std::vector<std::string> in(int i, std::vector<std::string> argv) const {
    argv.insert(argv.begin(), {"/usr/sbin/ip", "netns", "exec", ns(i)});
    return argv;
  }
};

std::size_t row_count(const std::string& out) {
  std::ifstream in(out + "/saccades.csv");
  return static_cast<std::size_t>(
      std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n'));
}
}  // namespace

TEST(MultiHost, CutLinkLosesNoPlanAndTheServerIsUsedAgainWhenItComesBack) {
  const Hosts hosts;
  if (!hosts.ok)
    GTEST_SKIP() << "needs root and network namespaces (ip netns, veth, bridge) to stand for several hosts";
  const std::string dir = eyeplant::test::test_dir("multihost");
  setenv("XDG_CACHE_HOME", (dir + "/cache").c_str(), 1);
  // deploy/dds/multihost.xml with this test's three addresses as the peers
  std::ifstream tin(EYEPLANT_MULTIHOST_CONFIG);
  std::stringstream xml;
  xml << tin.rdbuf();
  std::string cfg_text = std::regex_replace(xml.str(), std::regex("10\\.0\\.0\\."), "10.77.0.");
  const std::string cfg = dir + "/multihost.xml";
  std::ofstream(cfg) << cfg_text;
  const std::string domain = "7";  // each host is a network of its own: no clash with the loopback tests
  auto server = [&](int host, const std::string& id) {
    auto p =
        std::make_unique<Process>(hosts.in(host, {EYEPLANT_SERVER_BIN, "--id", id, "--workers", "1", "--surrogate",
                                                  EYEPLANT_TEST_SURROGATE, "--domain", domain, "--dds-config", cfg}),
                                  dir + "/" + id + ".log");
    EXPECT_TRUE(eyeplant::test::eventually(
        [&] { return p->output().find("ready in domain") != std::string::npos || !p->running(); },
        std::chrono::seconds(60)))
        << p->output();
    return p;
  };
  auto a = server(1, "hostA");
  auto b = server(2, "hostB");
  const std::string goals = dir + "/goals.csv", out = dir + "/out";
  constexpr int kGoals = 4000;  // with eight durations per plan: a batch of several seconds
  {
    std::ofstream f(goals);
    f << "goal_az_deg,goal_el_deg\n";
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> az(-25, 25), el(-20, 20);
    for (int i = 0; i < kGoals; ++i) f << az(rng) << "," << el(rng) << "\n";
  }
  Process batch(
      hosts.in(3, {EYEPLANT_BIN, "batch", "--goals", goals, "--out", out, "--planner", "narx", "--durations",
                   "30,51,72,90,111,129,150,171", "--in-flight", "16", "--domain", domain, "--dds-config", cfg}),
      dir + "/batch.log");
  ASSERT_TRUE(eyeplant::test::eventually([&] { return row_count(out) > 60; }, std::chrono::seconds(120)))
      << batch.output();
  hosts.link(1, false);  // host A's cable out, for twice the 2 s lease
  const std::size_t at_cut = row_count(out);
  std::this_thread::sleep_for(std::chrono::seconds(4));
  ASSERT_TRUE(batch.running()) << "the batch ended before the link came back: make it longer";
  hosts.link(1, true);
  const std::size_t at_restore = row_count(out);
  ASSERT_EQ(batch.wait(std::chrono::seconds(300)), 0) << batch.output();

  std::ifstream in(out + "/saccades.csv");
  std::string line;
  std::getline(in, line);
  std::map<int, int> seen;
  std::size_t k = 0;
  int from_a_after = 0, from_b_during = 0;
  while (std::getline(in, line)) {
    ++k;
    const int i = std::stoi(line.substr(0, line.find(',')));
    ++seen[i];
    EXPECT_NE(line.find(",ok,"), std::string::npos) << line;
    const std::string src = eyeplant::test::csv_cell(line, eyeplant::test::kSourceColumn);
    if (k > at_cut + 16 && k <= at_restore) {
      from_b_during += src == "hostB";
      EXPECT_NE(src, "hostA") << "row " << k << ": host A answered while cut off";
    }
    if (k > at_restore + 16 && src == "hostA") ++from_a_after;
  }
  EXPECT_EQ(seen.size(), static_cast<std::size_t>(kGoals));
  for (const auto& [i, n] : seen) EXPECT_EQ(n, 1) << "goal " << i;
  EXPECT_GT(from_b_during, 0);
  EXPECT_GT(from_a_after, 0) << "host A was not used again after its link came back";
  EXPECT_NE(batch.output().find("re-sending"), std::string::npos) << batch.output();
}
