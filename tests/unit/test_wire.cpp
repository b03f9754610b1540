// The wire contract: every message to its IDL form and back gives what went in, bounds are refused with the
// bound named, and the status and mode maps are explicit and total.
#include <gtest/gtest.h>

#include "eyeplant/wire/robot_convert.hpp"
#include "eyeplant/wire/service/convert.hpp"

using namespace eyeplant;
using namespace eyeplant::wire;

namespace {
Sample sample(double t, int k) {
  Sample s;
  s.t_ms = t;
  s.r = Vec3(0.01 * k, -0.02, 0.03);
  s.omega = Vec3(1.0, -2.0 * k, 3.0);
  s.tension << 1, 2, 3, 0, 5, 6;
  s.slack_mask = 1u << 3;  // the cable with zero tension
  return s;
}

Saccade full_saccade() {
  Saccade s;
  Plan& p = s.plan;
  p.duration_ms = 129;
  p.plan_time_ms = 7.5;
  for (const CostTermSpec& t : cost_terms()) {
    p.weights[t.term] = 0.5 + static_cast<int>(t.term);
    p.costs[t.term] = 10.0 + static_cast<int>(t.term);
  }
  p.weights.beta = 0.02;
  p.weights.window = 7;
  p.costs.total = 99.0;
  p.sweep = {{30, p.costs}, {51, p.costs}};
  p.sweep[1].costs.total = 42.0;
  p.goal = Vec3(0.03, -0.1, 0.12);
  p.rest_start = Vec6::Constant(2.0);
  p.rest_goal << 1, 2, 3, 4, 5, 6;
  p.commands = {Vec6::Constant(1.5), Vec6::Constant(2.5)};
  s.execution.trajectory.samples = {sample(0.0, 1), sample(1.0, 2), sample(2.0, 3)};
  SaccadeMetrics& m = s.execution.metrics;
  m.final_error_deg = 0.1;
  m.final_rotation_error_deg = 0.2;
  m.peak_velocity_deg_s = 400.0;
  m.slack = true;
  m.slack_samples = 3;
  m.settles = true;
  m.drift_deg = 0.01;
  s.prediction_error_deg = 0.3;
  s.status = PlanStatus::Ok;
  return s;
}
}  // namespace

TEST(Wire, PlanRequestRoundTripsEveryField) {
  PlanCall c;
  c.header = {123456789u, 42};
  c.planner = "linear";
  c.request.start = Vec3(0.01, -0.02, 0.05);
  c.request.goal = Vec3(0.0, 0.1, -0.2);
  c.request.durations_ms = {30, 51, 90};
  c.request.execution.hold_ms = 250;
  c.request.goal_kind = GoalKind::Gaze;
  c.request.execution.noise_seed = 987654321u;
  c.request.feedback_gains = true;
  for (const CostTermSpec& t : cost_terms())
    c.request.weights.lambda[static_cast<int>(t.term)] = 1.0 + static_cast<int>(t.term);
  c.request.weights.beta = 0.03;
  c.request.weights.window = 9;
  c.plant = R"({"spindle_radius_m": 0.011})";
  const PlanRequestOut out = plan_request_msg(c);
  const PlanCall back = plan_call_from(out.msg);
  EXPECT_EQ(back.header.client_id, c.header.client_id);
  EXPECT_EQ(back.header.sequence_number, 42);
  EXPECT_EQ(back.planner, "linear");
  EXPECT_EQ(back.request.start, c.request.start);
  EXPECT_EQ(back.request.goal, c.request.goal);
  EXPECT_EQ(back.request.durations_ms, c.request.durations_ms);
  EXPECT_EQ(back.request.execution.hold_ms, 250);
  EXPECT_EQ(back.request.goal_kind, GoalKind::Gaze);
  EXPECT_EQ(back.request.execution.noise_seed, 987654321u);
  EXPECT_TRUE(back.request.feedback_gains);
  for (int i = 0; i < kCostTerms; ++i) EXPECT_EQ(back.request.weights.lambda[i], c.request.weights.lambda[i]) << i;
  EXPECT_EQ(back.request.weights.beta, 0.03);
  EXPECT_EQ(back.request.weights.window, 9);
  EXPECT_EQ(back.plant, c.plant);
  EXPECT_TRUE(back.refusal.empty());

  // what a request leaves out stays out: the planner's defaults apply on the server
  PlanCall partial;
  partial.planner = "narx";
  partial.request.weights.lambda[static_cast<int>(CostTerm::Energy)] = 0.0;
  const PlanCall p2 = plan_call_from(plan_request_msg(partial).msg);
  EXPECT_EQ(p2.request.weights.lambda[static_cast<int>(CostTerm::Energy)], 0.0);
  EXPECT_FALSE(p2.request.weights.lambda[static_cast<int>(CostTerm::Accuracy)].has_value());
  EXPECT_FALSE(p2.request.weights.beta.has_value());
  EXPECT_FALSE(p2.request.weights.window.has_value());
  EXPECT_EQ(p2.request.goal_kind, GoalKind::Orientation);
}

TEST(Wire, UnknownGoalKindIsARefusalNamingTheKinds) {
  PlanRequestOut out = plan_request_msg({});
  out.msg.goal_kind = 7;
  const PlanCall c = plan_call_from(out.msg);
  EXPECT_NE(c.refusal.find("unknown goal kind 7"), std::string::npos) << c.refusal;
  EXPECT_NE(c.refusal.find("GOAL_GAZE = 1"), std::string::npos) << c.refusal;
}

TEST(Wire, UnknownCostTermIsARefusalNamingTheKnownOnes) {
  PlanRequestOut out = plan_request_msg({});
  std::vector<NamedMsg> weights(1);
  copy_string(weights[0].name, "jerk");
  weights[0].value = 1.0;
  out.msg.weights = {1, 1, weights.data(), false};
  const PlanCall c = plan_call_from(out.msg);
  EXPECT_NE(c.refusal.find("unknown cost term 'jerk'"), std::string::npos) << c.refusal;
  EXPECT_NE(c.refusal.find(cost_term_names()), std::string::npos) << c.refusal;
}

TEST(Wire, RequestsBeyondTheBoundsAreRefusedNamingTheBound) {
  PlanCall c;
  c.planner = "narx";
  c.request.durations_ms.assign(65, 90);
  try {
    plan_request_msg(c);
    FAIL() << "65 durations were accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at most 64 candidate durations"), std::string::npos) << e.what();
  }
  c.request.durations_ms.assign(64, 90);
  EXPECT_NO_THROW(plan_request_msg(c));
  c.planner = std::string(17, 'x');
  EXPECT_THROW(plan_request_msg(c), std::invalid_argument);
  c.planner = "narx";
  c.request.durations_ms.clear();
  c.plant = std::string(8193, ' ');
  EXPECT_THROW(plan_request_msg(c), std::invalid_argument);
  StepCall s;
  s.commands.assign(10001, Vec6::Constant(2.0));
  try {
    step_request_msg(s);
    FAIL() << "10001 commands were accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at most 10000 commands"), std::string::npos) << e.what();
  }
}

TEST(Wire, PlanReplyRoundTripsEveryField) {
  Saccade s = full_saccade();
  for (std::size_t k = 0; k < s.plan.commands.size(); ++k)  // every entry its own value: the layout is checked
    s.gains.push_back(TrackingGain::NullaryExpr(
        [k](Eigen::Index i, Eigen::Index j) { return static_cast<double>(100 * k + 10 * i + j) + 0.5; }));
  const PlanReplyOut out = plan_reply_msg({7u, 8}, s, "server-a");
  const PlanAnswer a = plan_answer_from(out.msg);
  EXPECT_EQ(a.header.client_id, 7u);
  EXPECT_EQ(a.header.sequence_number, 8);
  EXPECT_EQ(a.status, ReplyStatus::Ok);
  EXPECT_EQ(a.server_id, "server-a");
  const Plan& p = a.saccade.plan;
  EXPECT_EQ(p.duration_ms, 129);
  EXPECT_EQ(p.plan_time_ms, 7.5);
  for (const CostTermSpec& t : cost_terms()) {
    EXPECT_EQ(p.weights[t.term], s.plan.weights[t.term]) << t.name;
    EXPECT_EQ(p.costs[t.term], s.plan.costs[t.term]) << t.name;
  }
  EXPECT_EQ(p.weights.beta, 0.02);
  EXPECT_EQ(p.weights.window, 7);
  EXPECT_EQ(p.costs.total, 99.0);
  ASSERT_EQ(p.sweep.size(), 2u);
  EXPECT_EQ(p.sweep[1].duration_ms, 51);
  EXPECT_EQ(p.sweep[1].costs.total, 42.0);
  EXPECT_EQ(p.sweep[1].costs[CostTerm::Energy], s.plan.costs[CostTerm::Energy]);
  EXPECT_EQ(p.rest_start, s.plan.rest_start);
  EXPECT_EQ(p.rest_goal, s.plan.rest_goal);
  EXPECT_EQ(p.goal, s.plan.goal);
  EXPECT_EQ(p.commands, s.plan.commands);
  ASSERT_EQ(a.saccade.gains.size(), s.gains.size());
  for (std::size_t k = 0; k < s.gains.size(); ++k) EXPECT_EQ(a.saccade.gains[k], s.gains[k]) << k;
  ASSERT_EQ(out.gains.size(), s.gains.size());
  EXPECT_EQ(out.gains[1].r[2], s.execution.trajectory.samples[1].r(2));  // each gain at its sample's state
  EXPECT_EQ(out.gains[1].k[1], s.gains[1](0, 1));                        // row-major
  const auto& x = a.saccade.execution.trajectory.samples;
  ASSERT_EQ(x.size(), 3u);
  for (std::size_t k = 0; k < x.size(); ++k) {
    const Sample& want = s.execution.trajectory.samples[k];
    EXPECT_EQ(x[k].t_ms, want.t_ms);
    EXPECT_EQ(x[k].r, want.r);
    EXPECT_EQ(x[k].omega, want.omega);
    EXPECT_EQ(x[k].tension, want.tension);
    EXPECT_EQ(x[k].slack_mask, want.slack_mask);  // the slack cable is the one with zero tension
  }
  const SaccadeMetrics& m = a.saccade.execution.metrics;
  EXPECT_EQ(m.final_error_deg, 0.1);
  EXPECT_EQ(m.final_rotation_error_deg, 0.2);
  EXPECT_EQ(m.peak_velocity_deg_s, 400.0);
  EXPECT_TRUE(m.slack);
  EXPECT_EQ(m.slack_samples, 3);
  EXPECT_TRUE(m.settles);
  EXPECT_EQ(m.drift_deg, 0.01);
  EXPECT_EQ(a.saccade.prediction_error_deg, 0.3);

  const PlanAnswer e = plan_answer_from(plan_error_msg({1u, 2}, ReplyStatus::OutOfRange, "left the range", "b").msg);
  EXPECT_EQ(e.status, ReplyStatus::OutOfRange);
  EXPECT_EQ(e.saccade.status, PlanStatus::OutOfRange);
  EXPECT_EQ(e.saccade.message, "left the range");
}

TEST(Wire, StepRequestAndReplyRoundTrip) {
  StepCall c;
  c.header = {5u, 6};
  c.session = 77;
  c.surrogate = true;
  c.initial = Vec3(0.0, 0.1, -0.1);
  c.commands = {Vec6::Constant(1.0), Vec6::Constant(2.0)};
  c.plant = R"({"cable_wrapping": true})";
  c.noise_seed = 42;
  c.feedback.resize(2);
  c.feedback[1].planned = {Vec3(0.0, 0.01, 0.02), Vec3(0.3, -0.2, 0.1)};
  for (int i = 0; i < 36; ++i) c.feedback[1].k(i / 6, i % 6) = 0.5 * i - 3.0;  // row-major on the wire
  const StepCall back = step_call_from(step_request_msg(c).msg);
  EXPECT_EQ(back.noise_seed, 42u);
  ASSERT_EQ(back.feedback.size(), 2u);
  EXPECT_EQ(back.feedback[1].planned.r, c.feedback[1].planned.r);
  EXPECT_EQ(back.feedback[1].planned.w, c.feedback[1].planned.w);
  EXPECT_EQ(back.feedback[1].k, c.feedback[1].k);
  EXPECT_TRUE(back.feedback[0].k.isZero());
  EXPECT_EQ(back.plant, c.plant);
  EXPECT_EQ(back.header.sequence_number, 6);
  EXPECT_EQ(back.session, 77u);
  EXPECT_TRUE(back.surrogate);
  EXPECT_EQ(back.initial, c.initial);
  EXPECT_EQ(back.commands, c.commands);

  StepAnswer a;
  a.header = c.header;
  a.status = ReplyStatus::UnknownSession;
  a.message = "no session 77";
  a.server_id = "s";
  a.session = 77;
  a.surrogate = true;
  a.states = {sample(0, 1), sample(3, 2)};
  a.feedback_steps = 9;
  a.feedback_clips = 4;
  const StepAnswer b = step_answer_from(step_reply_msg(a).msg);
  EXPECT_EQ(b.feedback_steps, 9u);
  EXPECT_EQ(b.feedback_clips, 4u);
  EXPECT_EQ(b.status, ReplyStatus::UnknownSession);
  EXPECT_EQ(b.message, a.message);
  EXPECT_EQ(b.server_id, "s");
  EXPECT_EQ(b.session, 77u);
  EXPECT_TRUE(b.surrogate);
  ASSERT_EQ(b.states.size(), 2u);
  EXPECT_EQ(b.states[1].t_ms, 3.0);
  EXPECT_EQ(b.states[1].omega, a.states[1].omega);
}

TEST(Wire, ServerStatusRoundTrips) {
  const ServerInfo s{"id",
                     "1.2.3",
                     "eyeplant.id",
                     "abc",
                     "def",
                     "plan:linear step:physics",
                     2,
                     3,
                     1,
                     99,
                     4,
                     5,
                     {{"abc", 1.0}, {"0123", 0.25}}};
  const ServerInfo b = server_info_from(status_msg(s).msg);
  ASSERT_EQ(b.plants.size(), 2u);
  EXPECT_EQ(b.plants[1].plant_hash, "0123");
  EXPECT_EQ(b.plants[1].surrogate, 0.25);
  EXPECT_EQ(b.id, "id");
  EXPECT_EQ(b.version, "1.2.3");
  EXPECT_EQ(b.partition, "eyeplant.id");
  EXPECT_EQ(b.plant_hash, "abc");
  EXPECT_EQ(b.surrogate_hash, "def");
  EXPECT_EQ(b.capabilities, s.capabilities);
  EXPECT_EQ(b.workers, 2);
  EXPECT_EQ(b.queued, 3);
  EXPECT_EQ(b.in_flight, 1);
  EXPECT_EQ(b.served, 99u);
  EXPECT_EQ(b.sessions, 4u);
  EXPECT_EQ(b.clients, 5u);
}

TEST(Wire, StringsAreBoundedAndReadEvenWhenUnterminated) {
  char small[4];
  copy_string(small, "abcdef");
  EXPECT_STREQ(small, "abc");
  const char unterminated[3] = {'x', 'y', 'z'};
  EXPECT_EQ(read_string(unterminated), "xyz");
}

TEST(Wire, StatusMapsAreTotal) {
  for (PlanStatus s : {PlanStatus::Ok, PlanStatus::InvalidRequest, PlanStatus::Unreachable, PlanStatus::SolverFailed,
                       PlanStatus::OutOfRange}) {
    EXPECT_EQ(plan_status(reply_status(s)), s);
    EXPECT_STREQ(to_string(reply_status(s)), to_string(s));  // the same names in JSON and saccades.csv
  }
  EXPECT_EQ(reply_status_from(1234), ReplyStatus::InternalError);
  EXPECT_EQ(reply_status_from(eyeplant_interfaces_srv_dds__STATUS_SHUTTING_DOWN), ReplyStatus::ShuttingDown);
}

TEST(Wire, RobotMessagesRoundTripAndModesMapByName) {
  const MotorCommandMsg mc = motor_command_msg(11, 22, Vec6::Constant(2.5));
  EXPECT_EQ(mc.sequence_number, 11u);
  EXPECT_EQ(mc.stamp_ns, 22);
  EXPECT_EQ(motor_command_u(mc), Vec6::Constant(2.5));

  RobotMeasurement m;
  m.r = Vec3(0.1, 0.2, 0.3);
  m.w = Vec3(1, 2, 3);
  m.motor = Vec6::Constant(2.0);
  m.tension = Vec6::Constant(4.0);
  m.has_tension = true;
  m.command_sequence = 5;
  m.command_stamp_ns = 6;
  const EyeState e = eye_state_from(eye_state_msg(9, 10, m));
  EXPECT_EQ(e.sequence, 9u);
  EXPECT_EQ(e.stamp_ns, 10);
  EXPECT_EQ(e.command_sequence, 5u);
  EXPECT_EQ(e.command_stamp_ns, 6);
  EXPECT_EQ(e.r, m.r);
  EXPECT_EQ(e.w, m.w);
  EXPECT_EQ(e.motor, m.motor);
  EXPECT_EQ(e.tension, m.tension);
  EXPECT_TRUE(e.has_tension);

  for (RobotMode mode : {RobotMode::Running, RobotMode::Hold, RobotMode::Estop, RobotMode::Fault}) {
    RobotStatusInfo s;
    s.bridge_id = "b";
    s.robot = "emulated";
    s.fault = mode == RobotMode::Fault ? "link down" : "";
    s.mode = mode;
    s.u_min = 0.0;
    s.u_max = 8.0;
    s.max_slew = 1500.0;
    s.rate_hz = 1000.0;
    s.hold_timeout_ms = 100;
    s.hold = Vec6::Constant(2.0);
    s.ticks = 1, s.commands_received = 2, s.commands_missed = 3, s.commands_late = 4, s.commands_rejected = 5,
    s.range_clamps = 6;
    s.slew_clamps = 7, s.holds = 8, s.states_published = 9, s.states_missed = 10, s.frames_rejected = 11,
    s.overruns = 12;
    s.deadline_missed = 13;
    const RobotStatusInfo b = robot_status_from(robot_status_msg(s));
    EXPECT_EQ(b.mode, mode);
    EXPECT_EQ(b.fault, s.fault);
    EXPECT_EQ(b.hold, s.hold);
    EXPECT_EQ(b.u_max, 8.0);
    EXPECT_EQ(b.max_slew, 1500.0);
    EXPECT_EQ(b.hold_timeout_ms, 100);
    EXPECT_EQ(b.ticks + b.commands_received + b.commands_missed + b.commands_late + b.commands_rejected +
                  b.range_clamps + b.slew_clamps + b.holds + b.states_published + b.states_missed + b.frames_rejected +
                  b.overruns + b.deadline_missed,
              91u);
    EXPECT_EQ(robot_mode_from(robot_mode_code(mode)), mode);
  }
  RobotStatusMsg unknown = robot_status_msg({});
  unknown.mode = 17;
  EXPECT_THROW(robot_status_from(unknown), std::invalid_argument);
  EXPECT_FALSE(robot_mode_from(17).has_value());

  for (RobotControl c : {RobotControl::EmergencyStop, RobotControl::Reset, RobotControl::Hold}) {
    const RobotControlMsg msg = robot_control_msg(c, 3, 4);
    EXPECT_EQ(robot_control_from(msg.command), c);
    EXPECT_EQ(msg.sequence_number, 3u);
  }
  EXPECT_FALSE(robot_control_from(99).has_value());
}

// 021: a trajectory and the status's trajectory fields cross the wire intact; a state this side does not know is
// refused with a sentence; more points than the wire's bound cannot be written.
TEST(Wire, TrajectoriesAndTheirStatusRoundTrip) {
  MotorTrajectory t;
  t.id = 7;
  t.first_sequence = 1000;
  t.stamp_ns = 42;
  t.lead_ms = 20;
  t.period_ms = 1.0;
  for (int k = 0; k < 5; ++k) t.points.push_back(Vec6::Constant(2.0 + 0.1 * k));
  const MotorTrajectoryOut out = motor_trajectory_msg(t);
  const MotorTrajectory back = motor_trajectory_from(out.msg);
  EXPECT_EQ(back.id, 7u);
  EXPECT_EQ(back.first_sequence, 1000u);
  EXPECT_EQ(back.stamp_ns, 42);
  EXPECT_EQ(back.lead_ms, 20);
  EXPECT_EQ(back.period_ms, 1.0);
  EXPECT_EQ(back.points, t.points);
  EXPECT_TRUE(back.feedback.empty());
  for (int k = 0; k < 5; ++k) {
    MotorTrajectory::Feedback f;
    f.planned = {Vec3(0.01 * k, -0.02, 0.03), Vec3(0.5, -0.5 * k, 1.0)};
    f.k = TrackingGain::NullaryExpr([k](Eigen::Index i, Eigen::Index j) {
      return 1.0 * k + 0.1 * static_cast<double>(i) - 0.01 * static_cast<double>(j);
    });
    t.feedback.push_back(f);
  }
  const MotorTrajectory fb = motor_trajectory_from(motor_trajectory_msg(t).msg);
  ASSERT_EQ(fb.feedback.size(), 5u);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(fb.feedback[k].planned.r, t.feedback[k].planned.r);
    EXPECT_EQ(fb.feedback[k].planned.w, t.feedback[k].planned.w);
    EXPECT_EQ(fb.feedback[k].k, t.feedback[k].k);
  }
  t.feedback.pop_back();  // not one per point
  EXPECT_THROW(motor_trajectory_msg(t), std::invalid_argument);
  t.feedback.clear();
  t.points.resize(kMaxTrajectoryPoints + 1, Vec6::Zero());
  EXPECT_THROW(motor_trajectory_msg(t), std::invalid_argument);

  for (TrajectoryState state : {TrajectoryState::None, TrajectoryState::Waiting, TrajectoryState::Playing,
                                TrajectoryState::Done, TrajectoryState::Aborted, TrajectoryState::Refused}) {
    RobotStatusInfo s;
    s.control = state == TrajectoryState::Playing ? RobotControlSource::Trajectory : RobotControlSource::Stream;
    s.trajectory_state = state;
    s.trajectory_id = 3, s.trajectory_point = 4, s.trajectory_points_late = 5, s.stream_commands_ignored = 6;
    s.trajectory_message = "point 1 steps faster than the slew limit";
    s.feedback_state = state == TrajectoryState::Done ? FeedbackState::OpenLoop : FeedbackState::On;
    s.feedback_points = 11, s.feedback_clips = 12, s.feedback_dropped = 13;
    s.feedback_message = "the state left the gains' region";
    s.robot_plays_trajectories = state == TrajectoryState::Waiting;
    const RobotStatusInfo b = robot_status_from(robot_status_msg(s));
    EXPECT_EQ(b.robot_plays_trajectories, s.robot_plays_trajectories);
    EXPECT_EQ(b.feedback_state, s.feedback_state);
    EXPECT_EQ(b.feedback_points + b.feedback_clips + b.feedback_dropped, 36u);
    EXPECT_EQ(b.feedback_message, s.feedback_message);
    EXPECT_EQ(b.trajectory_state, state) << trajectory_state_name(state);
    EXPECT_EQ(b.control, s.control);
    EXPECT_EQ(b.trajectory_id + b.trajectory_point + b.trajectory_points_late + b.stream_commands_ignored, 18u);
    EXPECT_EQ(b.trajectory_message, s.trajectory_message);
  }
  RobotStatusMsg unknown = robot_status_msg({});
  unknown.trajectory_state = 9;
  EXPECT_THROW(robot_status_from(unknown), std::invalid_argument);
  unknown = robot_status_msg({});
  unknown.feedback_state = 5;
  EXPECT_THROW(robot_status_from(unknown), std::invalid_argument);
}
