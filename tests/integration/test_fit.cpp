// `eyeplant fit` through the service as a user runs it: two real servers over loopback DDS share the evaluations'
// saccades, the fit process is killed midway and run again, reusing the evaluations it kept, and the result is the
// fit of the same spec in one process.
#include <gtest/gtest.h>
#include <signal.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "service_env.hpp"

using namespace eyeplant;
using eyeplant::test::Process;

namespace {
std::size_t lines_of(const std::string& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string l; std::getline(in, l);) n += !l.empty();
  return n;
}

nlohmann::json json_of(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}
}  // namespace

TEST(Fit, KilledThroughTwoServersResumesReusingItsEvaluationsAndEqualsTheFitInProcess) {
  const test::ServiceEnv env("fit_resumed", 210);
  auto s1 = env.server("s1");
  auto s2 = env.server("s2");
  std::ofstream(env.dir + "/data.csv") << "# Carpenter's line, D = 2.2 A + 21 ms\n"
                                          "amplitude_deg,direction_deg,duration_ms\n"
                                          "5,0,32\n10,0,43\n15,90,54\n20,0,65\n25,0,76\n";
  const std::string spec = env.dir + "/spec.json", out = env.dir + "/fit", local = env.dir + "/fit-local";
  std::ofstream(spec) << R"({"data": "data.csv", "fit": ["duration_ms"], "planner": "linear",
                             "free": {"beta": [0.002, 0.05], "weights.energy": [0.05, 2]},
                             "max_evaluations": 40, "intervals": false})";
  {
    Process first(env.client({"fit", spec, "--out", out}), env.dir + "/first.log");
    ASSERT_TRUE(test::eventually([&] { return lines_of(out + "/evaluations.jsonl") >= 8 || !first.running(); },
                                 std::chrono::seconds(120)))
        << first.output();
    ASSERT_TRUE(first.running()) << "the fit ended before it could be killed: " << first.output();
    first.signal(SIGKILL);
    first.wait(std::chrono::seconds(5));
  }
  const std::size_t kept = lines_of(out + "/evaluations.jsonl");
  const auto [rc, log] =
      test::run(env.client({"fit", spec, "--out", out}), env.dir + "/second.log", std::chrono::seconds(300));
  ASSERT_EQ(rc, 0) << log;
  EXPECT_NE(log.find(std::to_string(kept) + " evaluation(s) kept"), std::string::npos) << log;
  const nlohmann::json fit = json_of(out + "/fit.json");
  EXPECT_GE(fit["evaluations"]["reused"].get<std::size_t>(), kept) << fit["evaluations"].dump();
  EXPECT_EQ(fit["evaluations"]["computed_now"].get<std::size_t>() + kept, lines_of(out + "/evaluations.jsonl"));
  // the two servers shared the evaluations' saccades
  std::set<std::string> sources;
  std::ifstream in(out + "/evaluations.jsonl");
  for (std::string l; std::getline(in, l);) {
    const nlohmann::json line = nlohmann::json::parse(l);
    for (const auto& s : line["sources"]) sources.insert(s.get<std::string>());
  }
  EXPECT_TRUE(sources.count("s1") && sources.count("s2")) << nlohmann::json(sources).dump();
  // the same fit in one process
  const auto [lrc, llog] = test::run(env.client({"fit", spec, "--out", local, "--local"}), env.dir + "/local.log",
                                     std::chrono::seconds(300));
  ASSERT_EQ(lrc, 0) << llog;
  const nlohmann::json here = json_of(local + "/fit.json");
  EXPECT_NEAR(fit["objective"]["start"].get<double>(), here["objective"]["start"].get<double>(), 1e-12);
  for (const auto& [name, v] : here["fitted"].items())
    EXPECT_NEAR(fit["fitted"][name].get<double>(), v.get<double>(), 1e-6 * std::abs(v.get<double>())) << name;
  EXPECT_EQ(fit["evaluations"]["calls"], here["evaluations"]["calls"]);
  // every row of the data in the table, measured and predicted
  std::ifstream table(out + "/table.csv");
  std::string header;
  std::getline(table, header);
  EXPECT_NE(header.find("duration_ms_measured,duration_ms_predicted"), std::string::npos) << header;
  EXPECT_NE(header.find("peak_velocity_deg_s_predicted"), std::string::npos) << header;
  EXPECT_EQ(lines_of(out + "/table.csv"), 6u);
  EXPECT_TRUE(std::filesystem::exists(out + "/figures/fit_data_model.gp"));
  EXPECT_TRUE(std::filesystem::exists(out + "/figures/main_sequence.gp"));
}
