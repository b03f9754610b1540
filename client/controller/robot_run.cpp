#include "controller/robot_run.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

#include "eyeplant/execution/execution.hpp"

namespace eyeplant::controller {

namespace {
Percentiles percentiles(std::vector<double> v) {
  Percentiles p;
  if (v.empty()) return p;
  std::sort(v.begin(), v.end());
  auto at = [&](double q) {
    return v[std::min(v.size() - 1, static_cast<std::size_t>(std::floor(q * static_cast<double>(v.size()))))];
  };
  p.p50 = at(0.5);
  p.p99 = at(0.99);
  p.max = v.back();
  return p;
}

Sample to_sample(const MeasuredState& s, double t_ms) {
  Sample x;
  x.t_ms = t_ms;
  x.r = s.r;
  x.omega = s.w;
  x.tension = s.tension;
  if (s.has_tension)
    for (int m = 0; m < kCables; ++m)
      if (s.tension(m) <= 0.0) x.slack_mask = static_cast<std::uint8_t>(x.slack_mask | (1u << m));
  return x;
}
}  // namespace

StreamStats stream_stats(const std::vector<SentCommand>& sent, const std::vector<MeasuredState>& states,
                         double period_us) {
  StreamStats st;
  st.commands_sent = sent.size();
  if (sent.empty()) return st;
  const std::uint64_t first = sent.front().sequence, last = sent.back().sequence;
  std::vector<bool> seen(sent.size(), false);
  std::vector<double> robot_lat, loop_lat, bridge_jitter, send_jitter;
  for (std::size_t k = 0; k < states.size(); ++k) {
    const MeasuredState& s = states[k];
    if (k > 0 && s.sequence > states[k - 1].sequence + 1) st.states_missed += s.sequence - states[k - 1].sequence - 1;
    if (k > 0 && s.sequence == states[k - 1].sequence + 1)
      bridge_jitter.push_back(std::abs(static_cast<double>(s.stamp_ns - states[k - 1].stamp_ns) * 1e-3 - period_us));
    if (s.command_sequence < first || s.command_sequence > last) continue;
    const std::size_t i = s.command_sequence - first;
    if (seen[i]) continue;  // latency to the first state showing the command
    seen[i] = true;
    robot_lat.push_back(static_cast<double>(s.stamp_ns - sent[i].stamp_ns) * 1e-3);
    loop_lat.push_back(static_cast<double>(s.received_ns - sent[i].stamp_ns) * 1e-3);
  }
  for (const SentCommand& c : sent) send_jitter.push_back(static_cast<double>(c.sent_mono_ns - c.scheduled_ns) * 1e-3);
  st.commands_missed = static_cast<std::size_t>(std::count(seen.begin(), seen.end(), false));
  st.robot_latency_us = percentiles(robot_lat);
  st.loop_latency_us = percentiles(loop_lat);
  st.send_jitter_us = percentiles(send_jitter);
  st.bridge_jitter_us = percentiles(bridge_jitter);
  return st;
}

RobotRun run_on_robot(RobotStream& robot, const PlanRequest& req, const Plan& plan, int settle_ms, Delivery delivery,
                      std::span<const wire::MotorTrajectory::Feedback> feedback) {
  if (!plan.ok() || plan.commands.empty())
    throw std::invalid_argument("run_on_robot: the plan failed; there is nothing to execute");
  if (!feedback.empty() && (feedback.size() != plan.commands.size() || delivery != Delivery::Trajectory))
    throw std::invalid_argument("run_on_robot: feedback is one per plan command, and played as a trajectory");
  robot.take_states();  // what came before is not this run's
  const std::vector<Vec6> settle(static_cast<std::size_t>(std::max(1, settle_ms)), plan.rest_start);
  std::vector<SentCommand> sent;
  wire::RobotStatusInfo done;
  if (delivery == Delivery::Stream) {
    robot.stream(settle);
    sent = robot.stream(plan.commands);
  } else {  // the settle and the plan as one trajectory; the plan's points are the commands measured against
    std::vector<Vec6> points = settle;
    points.insert(points.end(), plan.commands.begin(), plan.commands.end());
    std::vector<wire::MotorTrajectory::Feedback> fb;
    if (!feedback.empty()) {
      fb.assign(settle.size(), {{req.start, Vec3::Zero()}, TrackingGain::Zero()});  // the settle: open loop
      fb.insert(fb.end(), feedback.begin(), feedback.end());
    }
    sent = robot.send_trajectory(points, fb);
    sent.erase(sent.begin(), sent.begin() + static_cast<std::ptrdiff_t>(settle.size()));
    const wire::RobotStatusInfo st =
        robot.wait_for_trajectory(std::chrono::milliseconds(static_cast<long>(points.size()) + 5000));
    if (st.trajectory_state != wire::TrajectoryState::Done)
      throw std::runtime_error(std::string("the bridge ") + wire::trajectory_state_name(st.trajectory_state) +
                               " the trajectory: " + st.trajectory_message);
    done = st;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(30));  // the last states on their way
  const std::vector<MeasuredState> states = robot.take_states();

  RobotRun run;
  const std::uint64_t first = sent.front().sequence, last = sent.back().sequence;
  // the robot's run: from the last state before the first plan command took effect, through the state after the last
  const std::size_t none = states.size();
  std::size_t begin = none, end = none;
  for (std::size_t k = 0; k < states.size() && end == none; ++k) {
    if (begin == none && states[k].command_sequence >= first && states[k].command_sequence <= last) begin = k;
    if (states[k].command_sequence == last) end = k + 1;
  }
  if (begin == none || end == none)
    throw std::runtime_error("of " + std::to_string(states.size()) +
                             " robot states received, none shows the plan's commands " + std::to_string(first) + ".." +
                             std::to_string(last) + " applied (is the bridge in hold or emergency stop?)");
  const std::size_t from = begin > 0 ? begin - 1 : begin;
  // one sample per robot period, by the states' sequence numbers: a state lost on the way here is filled in
  // between its neighbours (and counted in states_missed), so that the samples stay 1 ms apart
  auto& samples = run.execution.trajectory.samples;
  for (std::size_t k = from; k < end; ++k) {
    if (k > from)
      for (std::uint64_t gap = states[k - 1].sequence + 1; gap < states[k].sequence; ++gap) {
        const double a = static_cast<double>(gap - states[k - 1].sequence) /
                         static_cast<double>(states[k].sequence - states[k - 1].sequence);
        MeasuredState mid = states[k - 1];
        mid.r = (1.0 - a) * states[k - 1].r + a * states[k].r;
        mid.w = (1.0 - a) * states[k - 1].w + a * states[k].w;
        mid.motor = (1.0 - a) * states[k - 1].motor + a * states[k].motor;
        mid.tension = (1.0 - a) * states[k - 1].tension + a * states[k].tension;
        samples.push_back(to_sample(mid, static_cast<double>(samples.size())));
        run.execution.applied.push_back(mid.motor);
      }
    samples.push_back(to_sample(states[k], static_cast<double>(samples.size())));
    if (k > from) run.execution.applied.push_back(states[k].motor);
  }
  run.start_error_deg = rotation_between_deg(states[from].r, req.start);
  run.execution.metrics = measure_run(run.execution.trajectory, req.goal, 1.0);

  run.stream = stream_stats(sent, states);
  if (delivery == Delivery::Trajectory) {  // the bridge applied every point on its own clock (it said done)
    run.stream = StreamStats{};
    run.stream.delivery = "trajectory";
    run.stream.commands_sent = sent.size();
    run.stream.states_missed = stream_stats(sent, states).states_missed;
    run.status = done;
    run.execution.feedback = done.feedback_state == wire::FeedbackState::On;
  }
  return run;
}

}  // namespace eyeplant::controller
