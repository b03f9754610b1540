#include "bridge/trajectory_run.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

namespace eyeplant::bridge {

using wire::TrajectoryState;

std::string TrajectoryRun::violation(const wire::MotorTrajectory& t, RobotMode mode, const Vec6& motors) const {
  if (mode == RobotMode::Estop) return "the robot is in emergency stop (reset it first)";
  if (std::abs(t.period_ms - limits_.period_ms) > 1e-9)
    return "its period is " + std::to_string(t.period_ms) + " ms, the bridge's " + std::to_string(limits_.period_ms) +
           " ms";
  if (t.points.empty()) return "it has no points";
  if (std::string why = tracking_points_violation(t.feedback, t.points.size()); !why.empty()) return why;
  if (t.lead_ms < 0 || t.lead_ms >= limits_.hold_timeout_ms)
    return "its lead must be 0 to " + std::to_string(limits_.hold_timeout_ms - 1) + " ms (below the hold timeout)";
  const double step = limits_.max_slew * limits_.period_ms * 1e-3 * (1.0 + 1e-9);
  // a robot that plays it itself takes point 0 as it is: it must be one step from where the motors are
  if (robot_.plays_trajectories() && t.points[0].allFinite() && (t.points[0] - motors).cwiseAbs().maxCoeff() > step)
    return "point 0 is further from the motors' present angles than the slew limit allows in one period";
  for (std::size_t k = 0; k < t.points.size(); ++k) {
    const Vec6& u = t.points[k];
    if (!u.allFinite()) return "point " + std::to_string(k) + " is not finite";
    if (u.minCoeff() < limits_.u_min || u.maxCoeff() > limits_.u_max)
      return "point " + std::to_string(k) + " leaves the motor range [" + std::to_string(limits_.u_min) + ", " +
             std::to_string(limits_.u_max) + "] rad";
    if (k > 0 && (u - t.points[k - 1]).cwiseAbs().maxCoeff() > step)
      return "point " + std::to_string(k) + " steps faster than the slew limit";
  }
  return {};
}

std::optional<std::uint64_t> TrajectoryRun::take(wire::MotorTrajectory t, RobotMode mode, const Vec6& motors,
                                                 std::int64_t now_ns) {
  id_ = t.id;
  point_ = 0;
  changed_ = true;
  if (const std::string why = violation(t, mode, motors); !why.empty()) {
    spdlog::warn("trajectory {} refused: {}", t.id, why);
    state_ = TrajectoryState::Refused;
    msg_ = why;
    control_ = wire::RobotControlSource::Stream;
    traj_.reset();
    feedback_.stop();
    robot_.stop_trajectory();
    return std::nullopt;
  }
  feedback_.start(std::move(t.feedback), t.first_sequence,
                  robot_.plays_trajectories()
                      ? "the robot plays trajectories from its own buffer: the bridge cannot correct them"
                      : "");
  state_ = TrajectoryState::Waiting;
  msg_.clear();
  control_ = wire::RobotControlSource::Trajectory;
  start_ns_ = now_ns + static_cast<std::int64_t>(t.lead_ms) * 1000000LL;
  underruns_before_ = underruns_;
  if (robot_.plays_trajectories())
    robot_.start_trajectory({t.first_sequence, t.stamp_ns,
                             static_cast<std::uint16_t>(std::ceil(t.lead_ms / limits_.period_ms - 1e-9)), t.points});
  const std::uint64_t last = t.first_sequence + t.points.size() - 1;
  traj_ = std::move(t);
  return last;
}

void TrajectoryRun::abort(const std::string& why) {
  if (state_ != TrajectoryState::Waiting && state_ != TrajectoryState::Playing) return;
  state_ = TrajectoryState::Aborted;
  msg_ = why + " at point " + std::to_string(point_);
  control_ = wire::RobotControlSource::Stream;
  traj_.reset();
  feedback_.stop();
  robot_.stop_trajectory();  // the next motor command aborts it on a robot that plays it
  changed_ = true;
}

void TrajectoryRun::stream_command_came() {
  if (state_ == TrajectoryState::Done) {
    control_ = wire::RobotControlSource::Stream;
    traj_.reset();
  } else {
    ++ignored_;
  }
}

bool TrajectoryRun::robot_playing() const {
  return robot_.plays_trajectories() && traj_ &&
         (state_ == TrajectoryState::Waiting || state_ == TrajectoryState::Playing);
}

void TrajectoryRun::point(std::size_t k, Vec6& u, wire::MotorCommandMsg& cmd) const {
  for (int i = 0; i < 6; ++i) cmd.u[i] = u(i);
  cmd.sequence_number = traj_->first_sequence + k;
  cmd.stamp_ns = traj_->stamp_ns;
}

// While the robot plays it: the point it reports applied (none before the first).
bool TrajectoryRun::robot_played(Vec6& u, wire::MotorCommandMsg& cmd) {
  const TrajectoryProgress p = robot_.progress();
  if (!p.known) return false;
  point_ = p.played;
  underruns_ = underruns_before_ + p.underruns;
  if (p.state == ReportFrame::Aborted) {
    abort("the robot aborted it");
    return false;
  }
  if (p.state == ReportFrame::Playing || p.state == ReportFrame::Done) state_ = TrajectoryState::Playing;
  if (p.played == 0) return false;
  const std::size_t k = std::min<std::size_t>(p.played, traj_->points.size()) - 1;
  u = traj_->points[k];
  point(k, u, cmd);
  if (p.state == ReportFrame::Done) {
    state_ = TrajectoryState::Done;
    changed_ = true;
  }
  return true;
}

bool TrajectoryRun::next(std::int64_t tick_ns, bool late, const RobotMeasurement* newest, Vec6& u,
                         wire::MotorCommandMsg& cmd) {
  if (robot_playing()) return robot_played(u, cmd);
  if (state_ == TrajectoryState::Waiting && tick_ns >= start_ns_) state_ = TrajectoryState::Playing;
  if (state_ == TrajectoryState::Waiting) return false;
  const bool playing = state_ == TrajectoryState::Playing;
  const std::size_t k = playing ? point_ : traj_->points.size() - 1;
  if (playing) {
    const wire::FeedbackState before = feedback_.state();
    u = feedback_.apply(k, traj_->points[k], newest);
    if (feedback_.state() != before) {
      spdlog::warn("trajectory {}: {}", traj_->id, feedback_.message());
      changed_ = true;
    }
  } else {
    u = traj_->points[k];
  }
  point(k, u, cmd);
  if (playing) {
    if (late) ++late_;
    if (++point_ == traj_->points.size()) {
      state_ = TrajectoryState::Done;
      changed_ = true;
    }
  }
  return true;
}

void TrajectoryRun::fill(wire::RobotStatusInfo& s) const {
  s.control = control_;
  s.trajectory_id = id_;
  s.trajectory_state = state_;
  s.trajectory_point = point_;
  s.trajectory_message = msg_;
  s.trajectory_points_late = late_;
  s.stream_commands_ignored = ignored_;
  s.trajectory_underruns = underruns_;
  s.feedback_state = feedback_.state();
  s.feedback_points = feedback_.points();
  s.feedback_clips = feedback_.clips();
  s.feedback_dropped = feedback_.dropped();
  s.feedback_message = feedback_.message();
}

}  // namespace eyeplant::bridge
