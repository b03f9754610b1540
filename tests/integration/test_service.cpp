// The DDS service as a user runs it: eyeplant-server and eyeplant clients as separate processes over
// loopback DDS, each test in its own domain.
#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <thread>

#include "eyeplant/io/csv.hpp"
#include "eyeplant/plant/plant_config.hpp"
#include "eyeplant/plant/plant_perturbation.hpp"
#include "raw_participant.hpp"
#include "service_env.hpp"

using namespace eyeplant;
using eyeplant::test::Process;

namespace {
using Env = test::ServiceEnv;
using test::goals_file;
std::string s(int v) { return std::to_string(v); }

// index -> source of every complete row of a batch's saccades.csv (a batch killed while writing leaves a partial
// line, which the resumed batch ignores too); fails on a repeated index
std::map<int, std::string> rows(const std::string& out) {
  std::ifstream in(out + "/saccades.csv");
  std::string line;
  std::getline(in, line);
  const auto columns = std::count(line.begin(), line.end(), ',');
  std::map<int, std::string> r;
  while (std::getline(in, line)) {
    if (std::count(line.begin(), line.end(), ',') != columns) continue;
    const int i = std::stoi(line.substr(0, line.find(',')));
    EXPECT_EQ(r.count(i), 0u) << "index " << i << " answered twice";
    EXPECT_NE(line.find(",ok,"), std::string::npos) << line;
    r[i] = test::csv_cell(line, test::kSourceColumn);
  }
  return r;
}

std::size_t row_count(const std::string& out) {
  std::ifstream in(out + "/saccades.csv");
  return static_cast<std::size_t>(
      std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n'));
}
}  // namespace

// Step clients close the loop through the wire (issue 31): a plan of the nominal plant with its gains, stepped in a
// session of the server's on a plant drawn 3 % about it (the request's plant), ends closer to the planned run with
// the gains than without; on the nominal plant the gains change nothing (the state is the planned one); the reply
// counts the corrected steps; gains of another count, not finite, or for a surrogate session are refused.
TEST(Service, AStepSessionWithAPlansGainsTracksItOnAnotherPlant) {
  const Env env("step_feedback", 159);
  auto srv = env.server("s1");
  client::RemoteClient c(env.remote());
  c.wait_for_servers();
  PlanRequest req;
  req.goal = rvec_from_az_el_deg(12.0, -8.0);
  req.durations_ms = {70};
  req.feedback_gains = true;
  Saccade plan;
  c.plan_all({req}, "linear", 1, [&](const client::RemotePlan& p) { plan = p.saccade; });
  ASSERT_TRUE(plan.ok()) << plan.message;
  const std::vector<Vec6>& u = plan.plan.commands;
  const std::vector<TrackingPoint> gains = tracking_points(plan);
  const Vec3 planned_end = plan.execution.trajectory.samples.back().r;
  const std::string robot = plant_params_to_json(perturbed_plant(default_plant_params(), PlantPerturbation{5})).dump();
  auto end_off_plan_deg = [&](const std::string& plant, const std::vector<TrackingPoint>& fb) {
    const wire::StepAnswer a = c.step("s1", 0, false, req.start, u, plant, fb);
    EXPECT_EQ(a.status, wire::ReplyStatus::Ok) << a.message;
    EXPECT_EQ(a.feedback_steps, fb.empty() ? 0u : u.size());
    EXPECT_EQ(a.feedback_clips, 0u);
    return a.states.empty() ? 180.0 : rotation_between_deg(a.states.back().r, planned_end);
  };
  const double nominal = end_off_plan_deg({}, gains), open = end_off_plan_deg(robot, {}),
               closed = end_off_plan_deg(robot, gains);
  std::printf(
      "a step session's end off the planned end: nominal plant with the gains %.2e deg; plant 3 %% off (seed "
      "5) open loop %.3f deg, with the gains %.3f deg\n",
      nominal, open, closed);
  EXPECT_LT(nominal, 1e-6);
  EXPECT_GT(open, 0.1) << "the drawn plant is not the model";
  EXPECT_LT(closed, 0.5 * open);

  std::vector<TrackingPoint> short_by_one(gains.begin(), gains.end() - 1);
  wire::StepAnswer a = c.step("s1", 0, false, req.start, u, {}, short_by_one);
  EXPECT_EQ(a.status, wire::ReplyStatus::InvalidRequest);
  EXPECT_NE(a.message.find("not one per point"), std::string::npos) << a.message;
  std::vector<TrackingPoint> bad = gains;
  bad[3].k(1, 1) = std::nan("");
  a = c.step("s1", 0, false, req.start, u, {}, bad);
  EXPECT_EQ(a.status, wire::ReplyStatus::InvalidRequest);
  EXPECT_NE(a.message.find("feedback at point 3 is not finite"), std::string::npos) << a.message;
  a = c.step("s1", 0, true, req.start, u, {}, gains);
  EXPECT_EQ(a.status, wire::ReplyStatus::InvalidRequest);
  EXPECT_NE(a.message.find("physics only"), std::string::npos) << a.message;
}

TEST(Service, PlanAndStepRoundTrips) {
  const Env env("roundtrip", 111);
  auto srv = env.server("s1");
  // a remote plan equals the local plan with the same surrogate (plans are deterministic)
  const std::vector<std::string> plan = {"plan",  "--planner",   "narx",  "--goal-deg",
                                         "12,-4", "--durations", "51,90", "--json"};
  auto args = env.client(plan);
  args.push_back("--remote");
  const auto [rc, out] = test::run(args, env.dir + "/remote.log");
  ASSERT_EQ(rc, 0) << out;
  std::vector<std::string> local = {EYEPLANT_BIN,  "plan",  "--planner", "narx",        "--goal-deg",           "12,-4",
                                    "--durations", "51,90", "--json",    "--surrogate", EYEPLANT_TEST_SURROGATE};
  const auto [rc2, out2] = test::run(local, env.dir + "/local.log");
  ASSERT_EQ(rc2, 0) << out2;
  const auto jr = nlohmann::json::parse(out.substr(out.find('{'))),
             jl = nlohmann::json::parse(out2.substr(out2.find('{')));
  EXPECT_EQ(jr["status"], "ok");
  EXPECT_EQ(jr["duration_ms"], jl["duration_ms"]);
  EXPECT_DOUBLE_EQ(jr["final_error_deg"].get<double>(), jl["final_error_deg"].get<double>());
  EXPECT_EQ(jr["commands"], jl["commands"]);

  // step on the server's physics = simulate in this process
  const std::string cmds = env.dir + "/cmds.csv";
  {
    std::ofstream f(cmds);
    f << "t_ms,u_IR,u_MR,u_SR,u_LR,u_IO,u_SO\n";
    for (int t = 0; t < 120; ++t) f << t << ",2," << (t < 30 ? 1.2 : 1.8) << ",2," << (t < 30 ? 2.8 : 2.2) << ",2,2\n";
  }
  const auto [rs, os] =
      test::run(env.client({"step", "--commands", cmds, "--out", env.dir + "/stepped.csv"}), env.dir + "/step.log");
  ASSERT_EQ(rs, 0) << os;
  const auto [rl, ol] = test::run({EYEPLANT_BIN, "simulate", "--commands", cmds, "--out", env.dir + "/simulated.csv"},
                                  env.dir + "/sim.log");
  ASSERT_EQ(rl, 0) << ol;
  const CsvTable a = read_csv(env.dir + "/stepped.csv"), b = read_csv(env.dir + "/simulated.csv");
  ASSERT_EQ(a.rows.size(), 121u);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t k = 0; k < a.rows.size(); ++k)
    for (int c = 0; c < 7; ++c) EXPECT_NEAR(a.rows[k][c], b.rows[k][c], 1e-9) << "row " << k << " col " << c;

  // the surrogate steps 3 ms and leaves tension and slack empty
  const std::string cmds3 = env.dir + "/cmds3.csv";
  {
    std::ofstream f(cmds3);
    f << "t_ms,u_IR,u_MR,u_SR,u_LR,u_IO,u_SO\n";
    for (int k = 0; k < 40; ++k) f << 3 * k << ",2,1.6,2,2.4,2,2\n";
  }
  const auto [rn, on] = test::run(
      env.client({"step", "--surrogate", "--commands", cmds3, "--out", env.dir + "/narx.csv"}), env.dir + "/stepn.log");
  ASSERT_EQ(rn, 0) << on;
  std::ifstream narx(env.dir + "/narx.csv");
  std::string header, second, line;
  std::getline(narx, header);
  std::getline(narx, second);
  std::getline(narx, line);
  EXPECT_EQ(line.substr(0, 2), "3,");
  EXPECT_NE(line.find(",,,,,,,"), std::string::npos) << line;
  srv->signal(SIGTERM);
  EXPECT_EQ(srv->wait(std::chrono::seconds(20)), 0) << srv->output();
}

TEST(Service, FourBatchClientsAtOnceGetEveryAnswerOnce) {
  const Env env("four_clients", 112);
  auto srv = env.server("s1");
  const std::string goals = goals_file(env.dir, 200, 3);
  std::vector<std::unique_ptr<Process>> clients;
  for (int c = 0; c < 4; ++c)
    clients.push_back(
        std::make_unique<Process>(env.client({"batch", "--goals", goals, "--out", env.dir + "/out" + s(c), "--planner",
                                              "linear", "--durations", "70,130", "--in-flight", "16"}),
                                  env.dir + "/client" + s(c) + ".log"));
  for (int c = 0; c < 4; ++c) {
    ASSERT_EQ(clients[c]->wait(std::chrono::seconds(240)), 0) << clients[c]->output();
    const auto r = rows(env.dir + "/out" + s(c));
    EXPECT_EQ(r.size(), 200u);
    EXPECT_EQ(r.begin()->first, 0);
    EXPECT_EQ(r.rbegin()->first, 199);
  }
}

TEST(Service, KilledServerLosesNoPlanAndARestartedOneIsUsedAgain) {
  const Env env("kill_restart", 113);
  auto s1 = env.server("s1");
  auto s2 = env.server("s2");
  const std::string goals = goals_file(env.dir, 400, 5), out = env.dir + "/out";
  Process batch(env.client({"batch", "--goals", goals, "--out", out, "--planner", "narx", "--durations", "51,90,129",
                            "--in-flight", "16"}),
                env.dir + "/batch.log");
  ASSERT_TRUE(test::eventually([&] { return row_count(out) > 40; }, std::chrono::seconds(120))) << batch.output();
  s1->signal(SIGKILL);  // no goodbye: the client must notice through the lease
  ASSERT_EQ(s1->wait(std::chrono::seconds(5)), -2);
  const std::size_t at_kill = row_count(out);
  s1 = env.server("s1");  // back under the same id
  ASSERT_EQ(batch.wait(std::chrono::seconds(240)), 0) << batch.output();
  const auto r = rows(out);
  ASSERT_EQ(r.size(), 400u);  // every plan answered exactly once
  int from_s1_after = 0, from_s2 = 0;
  std::size_t k = 0;
  std::vector<std::string> order;
  std::ifstream in(out + "/saccades.csv");
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const std::string src = test::csv_cell(line, test::kSourceColumn);
    if (++k > at_kill + 16 && src == "s1") ++from_s1_after;
    from_s2 += src == "s2";
  }
  EXPECT_GT(from_s2, 0);
  EXPECT_GT(from_s1_after, 0) << "the restarted server was not used again";
  EXPECT_NE(batch.output().find("re-sending"), std::string::npos) << batch.output();
}

TEST(Service, BadRequestsGetReasonsAndTheServerCarriesOn) {
  const Env env("flood", 114);
  auto srv = env.server("s1");
  client::RemoteClient c(env.remote());
  c.wait_for_servers();
  std::vector<PlanRequest> bad;
  std::vector<std::string> planners;
  for (int i = 0; i < 50; ++i) {
    PlanRequest r;
    r.goal = Vec3(0.0, 0.05, 0.1);
    switch (i % 6) {
      case 0:
        r.goal.y() = NAN;
        break;
      case 1:
        r.goal.z() = INFINITY;
        break;
      case 2:
        r.goal.z() = 0.9;
        break;  // outside the goal range
      case 3:
        r.durations_ms = {5, 100000};
        break;
      case 4:
        r.execution.hold_ms = -3;
        break;
      case 5:
        r.weights.beta = -1.0;
        break;
    }
    bad.push_back(r);
  }
  std::map<std::size_t, Saccade> replies;
  c.plan_all(bad, "linear", 50, [&](const client::RemotePlan& p) { replies[p.index] = p.saccade; });
  ASSERT_EQ(replies.size(), bad.size());
  for (const auto& [i, r] : replies) {
    EXPECT_EQ(r.status, PlanStatus::InvalidRequest) << i;
    EXPECT_FALSE(r.message.empty()) << i;
  }
  // an unknown planner
  std::map<std::size_t, Saccade> unknown;
  c.plan_all({PlanRequest{}}, "quantum", 1, [&](const client::RemotePlan& p) { unknown[p.index] = p.saccade; });
  EXPECT_EQ(unknown[0].status, PlanStatus::InvalidRequest);
  EXPECT_NE(unknown[0].message.find("unknown planner"), std::string::npos);
  // unknown session, non-finite commands and initial state
  const std::string id = c.live_servers().front();
  wire::StepAnswer st = c.step(id, 987654, false, Vec3::Zero(), {Vec6::Constant(2.0)});
  EXPECT_EQ(st.status, wire::ReplyStatus::UnknownSession) << st.message;
  st = c.step(id, 0, false, Vec3::Zero(), {Vec6::Constant(NAN)});
  EXPECT_EQ(st.status, wire::ReplyStatus::InvalidRequest) << st.message;
  st = c.step(id, 0, false, Vec3(0.0, NAN, 0.0), {Vec6::Constant(2.0)});
  EXPECT_EQ(st.status, wire::ReplyStatus::InvalidRequest) << st.message;
  // ... and good work still gets done
  PlanRequest good;
  good.goal = Vec3(0.0, -0.1, -0.1);
  good.durations_ms = {90};
  std::map<std::size_t, Saccade> ok;
  c.plan_all({good}, "narx", 1, [&](const client::RemotePlan& p) { ok[p.index] = p.saccade; });
  EXPECT_EQ(ok[0].status, PlanStatus::Ok) << ok[0].message;
  EXPECT_LT(ok[0].execution.metrics.final_error_deg, 3.0);
  st = c.step(id, 0, false, Vec3::Zero(), std::vector<Vec6>(10, Vec6::Constant(2.0)));
  EXPECT_EQ(st.status, wire::ReplyStatus::Ok);
  EXPECT_EQ(st.states.size(), 11u);
  const std::uint64_t session = st.session;
  st = c.step(id, session, false, Vec3::Zero(), std::vector<Vec6>(5, Vec6::Constant(2.0)));
  EXPECT_EQ(st.states.front().t_ms, 10.0);  // the session kept its state
  EXPECT_TRUE(srv->running());
}

TEST(Service, StopsCleanlyWithWorkInFlight) {
  const Env env("graceful", 115);
  auto s1 = env.server("s1", 1);
  auto s2 = env.server("s2", 1);
  const std::string goals = goals_file(env.dir, 120, 9), out = env.dir + "/out";
  Process batch(env.client({"batch", "--goals", goals, "--out", out, "--planner", "narx", "--durations", "51,90",
                            "--in-flight", "32"}),
                env.dir + "/batch.log");
  ASSERT_TRUE(test::eventually([&] { return row_count(out) > 10; }, std::chrono::seconds(120))) << batch.output();
  s1->signal(SIGTERM);
  EXPECT_EQ(s1->wait(std::chrono::seconds(30)), 0) << s1->output();
  EXPECT_NE(s1->output().find("shutting-down reply"), std::string::npos);
  ASSERT_EQ(batch.wait(std::chrono::seconds(240)), 0) << batch.output();
  EXPECT_EQ(rows(out).size(), 120u);
}

TEST(Service, IdleSessionsExpireAndSessionsAreNotShared) {
  const Env env("sessions", 116);
  auto srv = env.server("s1", 1, {"--session-idle-s", "1"});
  client::RemoteClient a(env.remote()), b(env.remote());
  a.wait_for_servers();
  b.wait_for_servers();
  const wire::StepAnswer open = a.step("s1", 0, false, Vec3::Zero(), {Vec6::Constant(2.0)});
  ASSERT_EQ(open.status, wire::ReplyStatus::Ok) << open.message;
  // another client cannot use it
  EXPECT_EQ(b.step("s1", open.session, false, Vec3::Zero(), {Vec6::Constant(2.0)}).status,
            wire::ReplyStatus::UnknownSession);
  EXPECT_EQ(a.step("s1", open.session, false, Vec3::Zero(), {Vec6::Constant(2.0)}).status, wire::ReplyStatus::Ok);
  std::this_thread::sleep_for(std::chrono::milliseconds(2600));  // idle beyond 1 s, and the server's 1 s sweep
  const wire::StepAnswer late = a.step("s1", open.session, false, Vec3::Zero(), {Vec6::Constant(2.0)});
  EXPECT_EQ(late.status, wire::ReplyStatus::UnknownSession);
  EXPECT_NE(late.message.find("expired"), std::string::npos) << late.message;
}

TEST(Service, InterruptedBatchResumesWithoutRedoing) {
  const Env env("resume", 117);
  auto srv = env.server("s1");
  const std::string goals = goals_file(env.dir, 300, 11), out = env.dir + "/out";
  const auto args = env.client(
      {"batch", "--goals", goals, "--out", out, "--planner", "narx", "--durations", "51,90", "--in-flight", "4"});
  {
    Process first(args, env.dir + "/first.log");
    ASSERT_TRUE(test::eventually([&] { return row_count(out) > 30; }, std::chrono::seconds(120))) << first.output();
    first.signal(SIGKILL);
    first.wait(std::chrono::seconds(5));
  }
  const std::size_t before = rows(out).size();
  ASSERT_GT(before, 20u);
  ASSERT_LT(before, 300u);
  Process second(args, env.dir + "/second.log");
  ASSERT_EQ(second.wait(std::chrono::seconds(240)), 0) << second.output();
  EXPECT_NE(second.output().find("resuming: " + std::to_string(before)), std::string::npos) << second.output();
  EXPECT_EQ(rows(out).size(), 300u);  // every goal exactly once across both runs
}

// A batch run again on its finished folder says so, instead of "0 saccade(s) planned ... final error p50 0.000 deg";
// with other options it is refused, naming them, and nothing of it is lost.
TEST(Service, AFinishedBatchSaysItIsFinishedAndOtherOptionsAreRefused) {
  const Env env("finished", 190);
  auto srv = env.server("s1");
  const std::string goals = goals_file(env.dir, 12, 5), out = env.dir + "/out";
  const auto args = env.client({"batch", "--goals", goals, "--out", out, "--planner", "linear"});
  const auto [rc1, first] = test::run(args, env.dir + "/first.log");
  ASSERT_EQ(rc1, 0) << first;
  EXPECT_NE(first.find("[12/12] "), std::string::npos) << first;
  const auto [rc2, again] = test::run(args, env.dir + "/again.log");
  ASSERT_EQ(rc2, 0) << again;
  EXPECT_NE(again.find(out + " was finished already: nothing planned now"), std::string::npos) << again;
  EXPECT_EQ(again.find("summary: 0 saccade(s)"), std::string::npos) << again;
  auto other = args;
  other.insert(other.end(), {"--weights", "energy=0.5"});
  const auto [rc3, refused] = test::run(other, env.dir + "/other.log");
  EXPECT_EQ(rc3, 1) << refused;
  EXPECT_NE(refused.find("holds a run made with other options: weights.energy"), std::string::npos) << refused;
  EXPECT_EQ(rows(out).size(), 12u);
}

// A long-running server keeps state per client (the request writers it has seen, the reply readers it has
// matched); the status counts the clients, and the count falls back once they have gone.
TEST(Service, ForgetsClientsThatHaveGone) {
  const Env env("departed", 118);
  auto srv = env.server("s1", 1);
  const auto clients = [&] {
    const auto [rc, out] = test::run(env.client({"status", "--json", "--wait-s", "1"}), env.dir + "/status.log");
    const auto j = nlohmann::json::parse(out, nullptr, false);
    return rc == 0 && !j.is_discarded() && j["servers"].size() == 1 ? j["servers"][0]["clients"].get<int>() : -1;
  };
  EXPECT_EQ(clients(), 0);
  const auto [text_rc, text] = test::run(env.client({"status", "--wait-s", "1"}), env.dir + "/status_text.log");
  EXPECT_EQ(text_rc, 0) << text;
  EXPECT_NE(text.find(", 1 worker, "), std::string::npos) << text;  // 017: not "1 workers"
  EXPECT_NE(text.find(", 0 clients, "), std::string::npos) << text;
  {
    client::RemoteClient a(env.remote()), b(env.remote());
    a.wait_for_servers();
    b.wait_for_servers();
    ASSERT_EQ(a.step("s1", 0, false, Vec3::Zero(), {Vec6::Constant(2.0)}).status, wire::ReplyStatus::Ok);
    ASSERT_EQ(b.step("s1", 0, true, Vec3::Zero(), {Vec6::Constant(2.0)}).status, wire::ReplyStatus::Ok);
    // the status reader itself sends no requests; the status is published once a second
    EXPECT_TRUE(test::eventually([&] { return clients() == 2; }, std::chrono::seconds(10)));
  }
  EXPECT_TRUE(test::eventually([&] { return clients() == 0; }, std::chrono::seconds(20)));
  const auto [rc, out] =
      test::run(env.client({"plan", "--remote", "--goal-deg", "10,5", "--planner", "linear"}), env.dir + "/plan.log");
  EXPECT_EQ(rc, 0) << out;
  EXPECT_TRUE(test::eventually([&] { return clients() == 0; }, std::chrono::seconds(20)));
}

// Every weight of the cost table, beta, the window and the feedback gains cross the wire: a remote plan that sets them
// all is the local plan with the same settings (before the cost table, the linear route's accuracy scale stayed
// behind).
TEST(Service, RemotePlanWithEveryWeightSetEqualsTheLocalPlan) {
  const Env env("weights", 119);
  auto srv = env.server("s1");
  const std::vector<std::string> settings = {
      "--weights",        "duration=1.5,accuracy=2,energy=0.4,equilibrium=0.5,last_input=2",
      "--beta",           "0.01",
      "--window",         "4",
      "--durations",      "51,90",
      "--goal-deg",       "14,-6",
      "--feedback-gains", "--json"};
  // every planner, and a 2D goal (its torsion searched on the server as here)
  for (const auto& [planner, goal] : std::vector<std::pair<std::string, std::string>>{
           {"linear", "3d"}, {"narx", "3d"}, {"physics", "3d"}, {"linear", "2d"}}) {
    std::vector<std::string> remote = {"plan", "--planner", planner, "--goal", goal, "--remote"};
    remote.insert(remote.end(), settings.begin(), settings.end());
    std::vector<std::string> local = {EYEPLANT_BIN, "plan", "--planner",   planner,
                                      "--goal",     goal,   "--surrogate", EYEPLANT_TEST_SURROGATE};
    local.insert(local.end(), settings.begin(), settings.end());
    const auto [rc, out] = test::run(env.client(remote), env.dir + "/remote-" + planner + ".log");
    ASSERT_EQ(rc, 0) << out;
    const auto [rc2, out2] = test::run(local, env.dir + "/local-" + planner + ".log");
    ASSERT_EQ(rc2, 0) << out2;
    const auto jr = nlohmann::json::parse(out.substr(out.find('{'))),
               jl = nlohmann::json::parse(out2.substr(out2.find('{')));
    EXPECT_EQ(jr["weights"], jl["weights"]) << planner;
    EXPECT_EQ(jr["weights"]["accuracy"], 2.0);
    EXPECT_EQ(jr["weights"]["window"], 4);
    EXPECT_EQ(jr["weights"]["beta_per_ms"], 0.01);
    EXPECT_EQ(jr["duration_ms"], jl["duration_ms"]) << planner;
    EXPECT_EQ(jr["costs"], jl["costs"]) << planner;
    EXPECT_EQ(jr["sweep"], jl["sweep"]) << planner;
    EXPECT_EQ(jr["commands"], jl["commands"]) << planner;
    EXPECT_EQ(jr["feedback_gains"], jl["feedback_gains"]) << planner;
    EXPECT_EQ(jr["feedback_gains"].size(), jr["commands"].size()) << planner;
    EXPECT_EQ(jr["planned_goal_torsion_deg"], jl["planned_goal_torsion_deg"]) << planner << " " << goal;
    if (goal == "2d") {
      EXPECT_GT(std::abs(jr["planned_goal_torsion_deg"].get<double>()), 0.1);
    }
  }
  // an unknown term is refused before anything is sent, naming the terms
  const auto [rc, out] =
      test::run(env.client({"plan", "--remote", "--goal-deg", "5,0", "--weights", "jerk=1"}), env.dir + "/bad.log");
  EXPECT_NE(rc, 0);
  EXPECT_NE(out.find("unknown cost term 'jerk' (the terms are duration, accuracy"), std::string::npos) << out;
}

// A plant no server knows, named by the requests: trained once on the machine (the second server waits for the
// first's training and loads it), its plans answered after it, and meanwhile its linear plans and the servers' own
// plant's plans at once; a configuration the checks refuse is refused with their sentence.
TEST(Service, APlantVariantIsTrainedOnceAndServedWhileOthersAreAnswered) {
  const Env env("variant", 120);
  auto s1 = env.server("s1", 2, {"--surrogate-recipe", "quick"});
  auto s2 = env.server("s2", 2, {"--surrogate-recipe", "quick"});
  client::RemoteClient c(env.remote());
  c.wait_for_servers(2);
  PlantParams p = default_plant_params();
  p.spindle_radius = 0.0105;
  p.cable_stiffness = 22.0;
  const std::string plant = plant_params_to_json(p).dump();
  std::vector<PlanRequest> many(8);
  for (int i = 0; i < 8; ++i) many[i].goal = rvec_from_az_el_deg(-14.0 + 4.0 * i, 3.0), many[i].durations_ms = {90};
  std::map<std::size_t, Saccade> variant;
  std::thread planning([&] {
    c.plan_all(
        many, "narx", 8, [&](const client::RemotePlan& r) { variant[r.index] = r.saccade; }, {}, plant);
  });
  // while the variant's surrogate trains: a linear plan for it, and a surrogate plan for the servers' own plant
  client::RemoteClient other(env.remote());
  other.wait_for_servers(2);
  const auto t0 = std::chrono::steady_clock::now();
  Saccade lin, own;
  other.plan_all(
      {many[0]}, "linear", 1, [&](const client::RemotePlan& r) { lin = r.saccade; }, {}, plant);
  other.plan_all({many[1]}, "narx", 1, [&](const client::RemotePlan& r) { own = r.saccade; });
  const double meanwhile = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  planning.join();
  EXPECT_TRUE(lin.ok()) << lin.message;
  EXPECT_TRUE(own.ok()) << own.message;
  ASSERT_EQ(variant.size(), 8u);
  for (const auto& [i, r] : variant) EXPECT_TRUE(r.ok()) << i << ": " << r.message;
  std::printf(
      "variant: 8 surrogate plans after its training; a linear plan for it and a plan on the own plant meanwhile in "
      "%.2f s\n",
      meanwhile);
  // trained once: one server trained, any other found the lock held and loaded what was trained
  const std::string log1 = s1->output(), log2 = s2->output();
  const int trainings = (log1.find("training the quick one") != std::string::npos) +
                        (log2.find("training the quick one") != std::string::npos);
  EXPECT_EQ(trainings, 1) << log1 << "\n----\n" << log2;
  // the status lists the variant, its surrogate loaded, on the servers that serve it
  EXPECT_TRUE(test::eventually(
      [&] {
        for (const char* id : {"s1", "s2"})
          if (const auto info = c.server_info(id))
            for (const wire::PlantHeld& h : info->plants)
              if (h.plant_hash == plant_hash(p) && h.surrogate == 1.0) return true;
        return false;
      },
      std::chrono::seconds(5)));
  // a configuration the checks refuse: the sentence names the field
  PlantParams bad = p;
  nlohmann::json j = plant_params_to_json(bad);
  j["spindle_radius_m"] = -1.0;
  Saccade refused;
  EXPECT_THROW(c.plan_all(
                   {many[0]}, "linear", 1, [&](const client::RemotePlan& r) { refused = r.saccade; }, {}, j.dump()),
               std::invalid_argument);
  test::RawParticipant raw(env.domain, EYEPLANT_DDS_CONFIG, "s1");
  raw.wait_matched();
  wire::PlanRequestOut out = wire::plan_request_msg({{5u, 1}, "linear", many[0], {}, {}});
  wire::copy_string(out.msg.plant, j.dump());
  raw.write(out.msg);
  std::string message;
  raw.take_plan_replies(
      5u,
      [&](const wire::PlanReplyMsg& m) {
        EXPECT_EQ(m.status, eyeplant_interfaces_srv_dds__STATUS_INVALID_REQUEST);
        message = wire::read_string(m.message);
        return true;
      },
      std::chrono::seconds(10));
  EXPECT_NE(message.find("'spindle_radius_m' must be a positive number"), std::string::npos) << message;
}

// The server's own plan atlases (issue 33): built in the background after the surrogate, with their progress in the
// log, while plans are answered (from the cold path); cached, so that a restarted server loads them instead of
// building; a grid it cannot build is refused with a sentence before anything starts.
TEST(Service, BuildsItsPlanAtlasesInTheBackgroundAndLoadsThemWhenRestarted) {
  const Env env("atlas", 220);
  {
    auto srv = env.server("s1", 1, {"--atlas", "1,3"});
    // answered at once, whether or not an atlas is ready
    const auto [rc, out] = test::run(env.client({"plan", "--remote", "--planner", "physics", "--goal-deg", "10,5"}),
                                     env.dir + "/plan.log");
    EXPECT_EQ(rc, 0) << out;
    EXPECT_NE(out.find("final error"), std::string::npos) << out;
    ASSERT_TRUE(
        test::eventually([&] { return srv->output().find("plan atlas of physics in use") != std::string::npos; },
                         std::chrono::seconds(120)))
        << srv->output();
    const std::string log = srv->output();
    EXPECT_NE(log.find("no plan atlas of narx yet: building it"), std::string::npos) << log;
    EXPECT_NE(log.find("plan atlas of physics: 50 % built"), std::string::npos) << log;
    EXPECT_NE(log.find("plan atlas of narx in use: 9 of 9 plans"), std::string::npos) << log;
    const auto [rc2, out2] = test::run(env.client({"plan", "--remote", "--planner", "physics", "--goal-deg", "10,5"}),
                                       env.dir + "/plan-warm.log");
    EXPECT_EQ(rc2, 0) << out2;
  }
  auto again = env.server("s2", 1, {"--atlas", "1,3"});
  ASSERT_TRUE(
      test::eventually([&] { return again->output().find("plan atlas of physics in use") != std::string::npos; },
                       std::chrono::seconds(30)))
      << again->output();
  EXPECT_EQ(again->output().find("building it"), std::string::npos) << again->output();
  const auto [rc, out] = test::run({EYEPLANT_SERVER_BIN, "--atlas", "1"}, env.dir + "/bad-atlas.log");
  EXPECT_NE(rc, 0);
  EXPECT_NE(out.find("an atlas grid is START,GOAL nodes per axis"), std::string::npos) << out;
}

// The server's own options: a typo, a domain beyond Cyclone's, a missing file, no workers; each a sentence naming the
// program and exit 1 (CLI11's own exit codes were 105-109), before any DDS participant.
TEST(Service, TheServerProgramRefusesBadOptionsWithASentence) {
  const std::string dir = test::test_dir("server_options");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--domian", "226"}, "eyeplant-server: The following arguments were not expected: 226 --domian"},
      {{"--domain", "231"}, "eyeplant-server: --domain: Value 231 not in range 0 to 230"},
      {{"--dds-config", dir + "/none.xml"}, "eyeplant-server: --dds-config: File does not exist"},
      {{"--workers", "0"}, "eyeplant-server: --workers: Value 0 not in range 1 to 64"}};
  int k = 0;
  for (const auto& [args, said] : cases) {
    std::vector<std::string> argv = {EYEPLANT_SERVER_BIN};
    argv.insert(argv.end(), args.begin(), args.end());
    const auto [rc, out] = test::run(argv, dir + "/case" + std::to_string(k++) + ".log");
    EXPECT_EQ(rc, 1) << out;
    EXPECT_NE(out.find(said), std::string::npos) << out;
  }
}
