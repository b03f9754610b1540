// Closing the loop on the robot (issue 31) as a user runs it: eyeplant-server, `eyeplant bridge` and `eyeplant
// execute` as separate processes over loopback DDS (domains 200-209 and 158). The bridge corrects each trajectory point
// by the LQR gains along the plan (linearize/tracking_lqr.hpp, bridge/feedback.hpp); execute adds corrective saccades
// aimed by the robot's error. On a robot whose plant is drawn at random from a seed (3 %, two rest lengths by up to
// 1 mm, 4 ms latency, a coil-like orientation sensor) targets-24 is run open loop, with feedback alone, with
// corrections alone and with both.
#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "controller/robot_stream.hpp"
#include "robot_env.hpp"

using namespace eyeplant;
using eyeplant::test::dds;
using eyeplant::test::Process;
using eyeplant::test::start;
using eyeplant::test::start_bridge;

namespace {
std::unique_ptr<Process> start_server(const std::string& dir, int domain) {
  setenv("XDG_CACHE_HOME", (dir + "/cache").c_str(), 1);
  return start({EYEPLANT_SERVER_BIN, "--id", "s1", "--workers", "1", "--surrogate", EYEPLANT_TEST_SURROGATE}, domain,
               dir + "/server.log", "ready in domain");
}

nlohmann::json execute_json(const std::string& dir, int domain, std::vector<std::string> extra,
                            const std::string& goal_deg = "12,-8") {
  std::vector<std::string> argv = {EYEPLANT_BIN, "execute", "--goal-deg", goal_deg, "--planner", "linear", "--json"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  for (const auto& a : dds(domain)) argv.push_back(a);
  const auto [rc, out] = test::run(argv, dir + "/execute.log");
  EXPECT_EQ(rc, 0) << out;
  if (rc != 0 || out.find('{') == std::string::npos) return {};
  return nlohmann::json::parse(out.substr(out.find('{'), out.rfind('}') - out.find('{') + 1));
}

// The rows of a CSV file, each cell by its column's name.
std::vector<std::map<std::string, std::string>> csv_rows(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream split(line);
    for (std::string c; std::getline(split, c, ',');) cells.push_back(c);
    if (header.empty()) {
      header = cells;
      continue;
    }
    rows.emplace_back();
    for (std::size_t c = 0; c < cells.size() && c < header.size(); ++c) rows.back()[header[c]] = cells[c];
  }
  return rows;
}

const std::vector<std::string> kPerturbedRobot = {"--robot-plant-seed", "5",     "--latency-ms", "4",
                                                  "--noise-r",          "0.0005"};
}  // namespace

// On the nominal robot (the model itself, no latency, no noise) the measured state is the planned one: the feedback
// term is zero to the numbers' precision and the run is the open-loop run; with a coil-like sensor's noise the
// feedback only feeds that noise back, and the end moves by less than the noise's SD of one sample (0.057 deg).
TEST(ClosedLoop, FeedbackOnTheNominalRobotChangesNothing) {
  const std::string dir = test::test_dir("closed_loop_nominal");
  const int domain = 200;
  auto server = start_server(dir, domain);
  for (const bool noisy : {false, true}) {
    auto br =
        start_bridge(dir, domain, noisy ? std::vector<std::string>{"--noise-r", "0.0005"} : std::vector<std::string>{});
    const nlohmann::json open = execute_json(dir, domain, {}), closed = execute_json(dir, domain, {"--feedback"});
    ASSERT_FALSE(open.is_null() || closed.is_null());
    // the end where the eye came to rest (the mean of the last 20 samples: one noisy sample is 0.057 deg off)
    const double e0 = open["closed_loop"]["primary_miss_deg"], e1 = closed["closed_loop"]["primary_miss_deg"];
    std::printf("nominal robot%s: end off the goal open loop %.4f deg, with feedback %.4f deg\n",
                noisy ? " (sensor noise 0.0005 half-rad)" : "", e0, e1);
    EXPECT_TRUE(closed["closed_loop"]["primary_feedback"].get<bool>());
    EXPECT_FALSE(open["closed_loop"]["primary_feedback"].get<bool>());
    EXPECT_LT(std::abs(e1 - e0), noisy ? 0.057 : 1e-4);
    br->signal(SIGTERM);
    ASSERT_EQ(br->wait(std::chrono::seconds(10)), 0) << br->output();
  }
}

// Trajectories with gains the bridge cannot use are refused with why; a state that leaves the gains' region turns
// feedback off for the rest of the trajectory (which plays on, open loop) and the status says so; corrections beyond
// the largest one are clipped and counted.
TEST(ClosedLoop, TheBridgeGuardsFeedbackAndCountsWhatItClips) {
  const std::string dir = test::test_dir("closed_loop_guard");
  const int domain = 201;
  auto br = start_bridge(dir, domain, {"--feedback-max-correction", "0.01"});
  controller::RobotStream r(domain, EYEPLANT_DDS_CONFIG);
  const Vec6 hold = r.wait_for_bridge(std::chrono::seconds(20)).hold;
  const std::vector<Vec6> points(300, hold);
  std::vector<wire::MotorTrajectory::Feedback> fb(points.size());  // planned: at rest at primary position
  fb[7].k(0, 0) = std::nan("");
  r.send_trajectory(points, fb);
  const auto refused = r.wait_for_trajectory(std::chrono::seconds(5));
  EXPECT_EQ(refused.trajectory_state, wire::TrajectoryState::Refused);
  EXPECT_NE(refused.trajectory_message.find("feedback at point 7 is not finite"), std::string::npos)
      << refused.trajectory_message;

  // planned 5 deg away from where the eye is: beyond the 3 deg region from the first state on
  for (auto& f : fb)
    f = {{Vec3(0.0, 0.0, std::tan(2.5 / 57.29577951308232)), Vec3::Zero()}, 1e-6 * TrackingGain::Identity()};
  r.send_trajectory(points, fb);
  const auto dropped = r.wait_for_trajectory(std::chrono::seconds(5));
  EXPECT_EQ(dropped.trajectory_state, wire::TrajectoryState::Done);
  EXPECT_EQ(dropped.feedback_state, wire::FeedbackState::OpenLoop);
  EXPECT_EQ(dropped.feedback_dropped, 1u);
  EXPECT_NE(dropped.feedback_message.find("left the gains' region"), std::string::npos) << dropped.feedback_message;

  // planned 0.5 deg away with a gain of 1000 rad/rad: 8.7 rad asked of motor 0, 0.01 rad given
  for (auto& f : fb) {
    f = {{Vec3(0.0, 0.0, std::tan(0.25 / 57.29577951308232)), Vec3::Zero()}, TrackingGain::Zero()};
    f.k(0, 2) = 1000.0;
  }
  r.take_states();
  r.send_trajectory(points, fb);
  const auto clipped = r.wait_for_trajectory(std::chrono::seconds(5));
  EXPECT_EQ(clipped.trajectory_state, wire::TrajectoryState::Done);
  EXPECT_EQ(clipped.feedback_state, wire::FeedbackState::On);
  EXPECT_GT(clipped.feedback_points, 250u);
  EXPECT_GT(clipped.feedback_clips, 250u);
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  double largest = 0.0;
  for (const auto& x : r.take_states()) largest = std::max(largest, std::abs(x.motor(0) - hold(0)));
  EXPECT_NEAR(largest, 0.01, 1e-9) << "the correction is clipped to 0.01 rad";
  br->signal(SIGTERM);
  ASSERT_EQ(br->wait(std::chrono::seconds(10)), 0) << br->output();
  EXPECT_NE(br->output().find("measured state to corrected command"), std::string::npos);
}

// The bridge measures the latency (by the command sequence a state names), nobody tells it: on the perturbed robot
// with 12 ms of latency (three times the other tests', the margin docs/service.md states), feedback still ends the
// saccades closer to their goals than open loop does.
TEST(ClosedLoop, FeedbackToleratesALatencyNobodyToldItOfWithinTheMargin) {
  const std::string dir = test::test_dir("closed_loop_latency");
  const int domain = 158;
  auto server = start_server(dir, domain);
  auto br = start_bridge(dir, domain, {"--robot-plant-seed", "5", "--latency-ms", "12", "--noise-r", "0.0005"});
  double open_sum = 0.0, closed_sum = 0.0;
  for (const char* goal : {"12,-8", "-10,6", "4,14"}) {
    const nlohmann::json open = execute_json(dir, domain, {}, goal),
                         closed = execute_json(dir, domain, {"--feedback"}, goal);
    ASSERT_FALSE(open.is_null() || closed.is_null());
    const double e0 = open["closed_loop"]["primary_miss_deg"], e1 = closed["closed_loop"]["primary_miss_deg"];
    std::printf("12 ms latency, goal %s deg: end off the goal open loop %.3f deg, with feedback %.3f deg\n", goal, e0,
                e1);
    EXPECT_TRUE(closed["closed_loop"]["primary_feedback"].get<bool>()) << "the guard did not drop it";
    open_sum += e0;
    closed_sum += e1;
  }
  EXPECT_LT(closed_sum, open_sum);
  br->signal(SIGTERM);
  ASSERT_EQ(br->wait(std::chrono::seconds(10)), 0) << br->output();
}

// The test: targets-24 on the nominal model, executed on a robot drawn from seed 5.
TEST(ClosedLoop, PerturbedRobotEndsOnTheGoalsWithFeedbackAndCorrectiveSaccades) {
  const std::string dir = test::test_dir("closed_loop_perturbed");
  const int domain = 202;
  auto server = start_server(dir, domain);
  auto br = start_bridge(dir, domain, kPerturbedRobot);
  std::map<std::string, nlohmann::json> got;
  for (const auto& [name, flags] :
       std::vector<std::pair<std::string, std::vector<std::string>>>{{"open_loop", {}},
                                                                     {"feedback", {"--feedback"}},
                                                                     {"corrections", {"--corrections", "3"}},
                                                                     {"closed_loop", {"--closed-loop"}}}) {
    std::vector<std::string> argv = {EYEPLANT_BIN, "execute", "--experiment", "targets-24",
                                     "--planner",  "linear",  "--out-dir",    dir + "/" + name};
    argv.insert(argv.end(), flags.begin(), flags.end());
    for (const auto& a : dds(domain)) argv.push_back(a);
    const auto [rc, out] = test::run(argv, dir + "/" + name + ".log");
    ASSERT_EQ(rc, 0) << out;
    const nlohmann::json summary = nlohmann::json::parse(std::ifstream(dir + "/" + name + "/summary.json"));
    got[name] = summary["corrective_saccades"];
    const nlohmann::json& j = got[name];
    std::printf(
        "%-12s %2d primary + %2d corrective saccades (%2d with feedback): end off the goal p50 %.3f max %.3f "
        "deg (primaries p50 %.3f max %.3f)\n",
        name.c_str(), j["primary_saccades"].get<int>(), j["corrective_saccades"].get<int>(),
        j["saccades_with_feedback"].get<int>(), j["final_error_deg"]["p50"].get<double>(),
        j["final_error_deg"]["max"].get<double>(), j["primary_error_deg"]["p50"].get<double>(),
        j["primary_error_deg"]["max"].get<double>());
    EXPECT_EQ(j["primary_saccades"], 24) << name;
    EXPECT_EQ(summary["saccades"], 24) << "the analyses are the primaries'";
    // saccades.csv: a row per saccade, each corrective one linked to a primary row before it
    std::set<std::string> primaries;
    int corrective = 0, with_feedback = 0;
    for (const auto& row : csv_rows(dir + "/" + name + "/saccades.csv")) {
      with_feedback += row.at("feedback") == "1";
      if (row.at("kind") == "primary") {
        primaries.insert(row.at("index"));
        continue;
      }
      ++corrective;
      EXPECT_EQ(row.at("kind"), "corrective");
      EXPECT_TRUE(primaries.count(row.at("primary"))) << row.at("index");
    }
    EXPECT_EQ(primaries.size(), 24u) << name;
    EXPECT_EQ(corrective, j["corrective_saccades"].get<int>()) << name;
    EXPECT_EQ(with_feedback, j["saccades_with_feedback"].get<int>()) << name;
  }
  const auto status = controller::RobotStream(domain, EYEPLANT_DDS_CONFIG).wait_for_bridge(std::chrono::seconds(10));
  EXPECT_EQ(status.commands_missed, 0u);
  EXPECT_EQ(status.trajectory_underruns, 0u);
  const nlohmann::json& open = got["open_loop"];
  const nlohmann::json& closed = got["closed_loop"];
  EXPECT_EQ(open["saccades_with_feedback"], 0);
  EXPECT_EQ(closed["saccades_with_feedback"].get<int>(),
            closed["primary_saccades"].get<int>() + closed["corrective_saccades"].get<int>());
  EXPECT_GT(open["final_error_deg"]["p50"].get<double>(), 0.3) << "the perturbed robot misses open loop";
  EXPECT_LE(closed["final_error_deg"]["p50"].get<double>(), 0.2);
  EXPECT_LE(closed["final_error_deg"]["max"].get<double>(), 0.5);
  EXPECT_GT(closed["corrective_saccades"].get<int>(), 0);
  EXPECT_EQ(got["corrections"]["saccades_with_feedback"], 0);
  br->signal(SIGTERM);
  ASSERT_EQ(br->wait(std::chrono::seconds(10)), 0) << br->output();
}
