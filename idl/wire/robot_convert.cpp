#include "eyeplant/wire/robot_convert.hpp"

#include <stdexcept>

#include "eyeplant/wire/fields.hpp"

namespace eyeplant::wire {

int32_t robot_mode_code(RobotMode m) {
  switch (m) {
    case RobotMode::Running:
      return eyeplant_interfaces_msg_dds__ROBOT_MODE_RUNNING;
    case RobotMode::Hold:
      return eyeplant_interfaces_msg_dds__ROBOT_MODE_HOLD;
    case RobotMode::Estop:
      return eyeplant_interfaces_msg_dds__ROBOT_MODE_ESTOP;
    case RobotMode::Fault:
      return eyeplant_interfaces_msg_dds__ROBOT_MODE_FAULT;
  }
  return eyeplant_interfaces_msg_dds__ROBOT_MODE_FAULT;
}

std::optional<RobotMode> robot_mode_from(int32_t code) {
  switch (code) {
    case eyeplant_interfaces_msg_dds__ROBOT_MODE_RUNNING:
      return RobotMode::Running;
    case eyeplant_interfaces_msg_dds__ROBOT_MODE_HOLD:
      return RobotMode::Hold;
    case eyeplant_interfaces_msg_dds__ROBOT_MODE_ESTOP:
      return RobotMode::Estop;
    case eyeplant_interfaces_msg_dds__ROBOT_MODE_FAULT:
      return RobotMode::Fault;
  }
  return std::nullopt;
}

int32_t robot_control_code(RobotControl c) {
  switch (c) {
    case RobotControl::EmergencyStop:
      return eyeplant_interfaces_msg_dds__ROBOT_CONTROL_ESTOP;
    case RobotControl::Reset:
      return eyeplant_interfaces_msg_dds__ROBOT_CONTROL_RESET;
    case RobotControl::Hold:
      return eyeplant_interfaces_msg_dds__ROBOT_CONTROL_HOLD;
  }
  return eyeplant_interfaces_msg_dds__ROBOT_CONTROL_ESTOP;
}

std::optional<RobotControl> robot_control_from(int32_t code) {
  switch (code) {
    case eyeplant_interfaces_msg_dds__ROBOT_CONTROL_ESTOP:
      return RobotControl::EmergencyStop;
    case eyeplant_interfaces_msg_dds__ROBOT_CONTROL_RESET:
      return RobotControl::Reset;
    case eyeplant_interfaces_msg_dds__ROBOT_CONTROL_HOLD:
      return RobotControl::Hold;
  }
  return std::nullopt;
}

MotorCommandMsg motor_command_msg(std::uint64_t sequence, std::int64_t stamp_ns, const Vec6& u) {
  MotorCommandMsg m{};
  m.sequence_number = sequence;
  m.stamp_ns = stamp_ns;
  for (int i = 0; i < 6; ++i) m.u[i] = u(i);
  return m;
}

Vec6 motor_command_u(const MotorCommandMsg& m) { return Eigen::Map<const Vec6>(m.u); }

EyeStateMsg eye_state_msg(std::uint64_t sequence, std::int64_t stamp_ns, const RobotMeasurement& s) {
  EyeStateMsg m{};
  m.sequence_number = sequence;
  m.stamp_ns = stamp_ns;
  m.command_sequence = s.command_sequence;
  m.command_stamp_ns = s.command_stamp_ns;
  for (int i = 0; i < 3; ++i) m.r[i] = s.r(i), m.w[i] = s.w(i);
  for (int i = 0; i < 6; ++i) m.motor[i] = s.motor(i), m.tension[i] = s.has_tension ? s.tension(i) : 0.0;
  m.has_tension = s.has_tension;
  return m;
}

EyeState eye_state_from(const EyeStateMsg& m) {
  EyeState s;
  s.sequence = m.sequence_number;
  s.stamp_ns = m.stamp_ns;
  s.command_sequence = m.command_sequence;
  s.command_stamp_ns = m.command_stamp_ns;
  s.r = Eigen::Map<const Vec3>(m.r);
  s.w = Eigen::Map<const Vec3>(m.w);
  s.motor = Eigen::Map<const Vec6>(m.motor);
  s.tension = Eigen::Map<const Vec6>(m.tension);
  s.has_tension = m.has_tension;
  return s;
}

RobotStatusMsg robot_status_msg(const RobotStatusInfo& s) {
  RobotStatusMsg m{};
  copy_string(m.bridge_id, s.bridge_id);
  copy_string(m.robot, s.robot);
  copy_string(m.fault, s.fault);
  m.mode = robot_mode_code(s.mode);
  m.u_min = s.u_min;
  m.u_max = s.u_max;
  m.max_slew = s.max_slew;
  m.hold_timeout_ms = s.hold_timeout_ms;
  m.rate_hz = s.rate_hz;
  for (int i = 0; i < 6; ++i) m.hold[i] = s.hold(i);
  m.ticks = s.ticks;
  m.commands_received = s.commands_received;
  m.commands_missed = s.commands_missed;
  m.commands_late = s.commands_late;
  m.commands_rejected = s.commands_rejected;
  m.range_clamps = s.range_clamps;
  m.slew_clamps = s.slew_clamps;
  m.holds = s.holds;
  m.states_published = s.states_published;
  m.states_missed = s.states_missed;
  m.frames_rejected = s.frames_rejected;
  m.overruns = s.overruns;
  m.deadline_missed = s.deadline_missed;
  m.control = s.control == RobotControlSource::Trajectory ? eyeplant_interfaces_msg_dds__CONTROL_TRAJECTORY
                                                          : eyeplant_interfaces_msg_dds__CONTROL_STREAM;
  m.trajectory_id = s.trajectory_id;
  m.trajectory_point = s.trajectory_point;
  m.trajectory_points_late = s.trajectory_points_late;
  m.stream_commands_ignored = s.stream_commands_ignored;
  m.trajectory_underruns = s.trajectory_underruns;
  m.robot_plays_trajectories = s.robot_plays_trajectories;
  copy_string(m.trajectory_message, s.trajectory_message);
  m.feedback_state = s.feedback_state == FeedbackState::On         ? eyeplant_interfaces_msg_dds__FEEDBACK_ON
                     : s.feedback_state == FeedbackState::OpenLoop ? eyeplant_interfaces_msg_dds__FEEDBACK_OPEN_LOOP
                                                                   : eyeplant_interfaces_msg_dds__FEEDBACK_NONE;
  m.feedback_points = s.feedback_points;
  m.feedback_clips = s.feedback_clips;
  m.feedback_dropped = s.feedback_dropped;
  copy_string(m.feedback_message, s.feedback_message);
  switch (s.trajectory_state) {
    case TrajectoryState::None:
      m.trajectory_state = eyeplant_interfaces_msg_dds__TRAJECTORY_NONE;
      break;
    case TrajectoryState::Waiting:
      m.trajectory_state = eyeplant_interfaces_msg_dds__TRAJECTORY_WAITING;
      break;
    case TrajectoryState::Playing:
      m.trajectory_state = eyeplant_interfaces_msg_dds__TRAJECTORY_PLAYING;
      break;
    case TrajectoryState::Done:
      m.trajectory_state = eyeplant_interfaces_msg_dds__TRAJECTORY_DONE;
      break;
    case TrajectoryState::Aborted:
      m.trajectory_state = eyeplant_interfaces_msg_dds__TRAJECTORY_ABORTED;
      break;
    case TrajectoryState::Refused:
      m.trajectory_state = eyeplant_interfaces_msg_dds__TRAJECTORY_REFUSED;
      break;
  }
  return m;
}

RobotStatusInfo robot_status_from(const RobotStatusMsg& m) {
  RobotStatusInfo s;
  const std::optional<RobotMode> mode = robot_mode_from(m.mode);
  if (!mode)
    throw std::invalid_argument("the bridge reports a robot mode this client does not know (" + std::to_string(m.mode) +
                                ")");
  s.mode = *mode;
  s.bridge_id = read_string(m.bridge_id);
  s.robot = read_string(m.robot);
  s.fault = read_string(m.fault);
  s.u_min = m.u_min;
  s.u_max = m.u_max;
  s.max_slew = m.max_slew;
  s.hold_timeout_ms = m.hold_timeout_ms;
  s.rate_hz = m.rate_hz;
  s.hold = Eigen::Map<const Vec6>(m.hold);
  s.ticks = m.ticks;
  s.commands_received = m.commands_received;
  s.commands_missed = m.commands_missed;
  s.commands_late = m.commands_late;
  s.commands_rejected = m.commands_rejected;
  s.range_clamps = m.range_clamps;
  s.slew_clamps = m.slew_clamps;
  s.holds = m.holds;
  s.states_published = m.states_published;
  s.states_missed = m.states_missed;
  s.frames_rejected = m.frames_rejected;
  s.overruns = m.overruns;
  s.deadline_missed = m.deadline_missed;
  s.control = m.control == eyeplant_interfaces_msg_dds__CONTROL_TRAJECTORY ? RobotControlSource::Trajectory
                                                                           : RobotControlSource::Stream;
  s.trajectory_id = m.trajectory_id;
  s.trajectory_point = m.trajectory_point;
  s.trajectory_points_late = m.trajectory_points_late;
  s.stream_commands_ignored = m.stream_commands_ignored;
  s.trajectory_underruns = m.trajectory_underruns;
  s.robot_plays_trajectories = m.robot_plays_trajectories;
  s.trajectory_message = read_string(m.trajectory_message);
  switch (m.feedback_state) {
    case eyeplant_interfaces_msg_dds__FEEDBACK_NONE:
      s.feedback_state = FeedbackState::None;
      break;
    case eyeplant_interfaces_msg_dds__FEEDBACK_ON:
      s.feedback_state = FeedbackState::On;
      break;
    case eyeplant_interfaces_msg_dds__FEEDBACK_OPEN_LOOP:
      s.feedback_state = FeedbackState::OpenLoop;
      break;
    default:
      throw std::invalid_argument("the bridge reports a feedback state this client does not know (" +
                                  std::to_string(m.feedback_state) + ")");
  }
  s.feedback_points = m.feedback_points;
  s.feedback_clips = m.feedback_clips;
  s.feedback_dropped = m.feedback_dropped;
  s.feedback_message = read_string(m.feedback_message);
  switch (m.trajectory_state) {
    case eyeplant_interfaces_msg_dds__TRAJECTORY_NONE:
      s.trajectory_state = TrajectoryState::None;
      break;
    case eyeplant_interfaces_msg_dds__TRAJECTORY_WAITING:
      s.trajectory_state = TrajectoryState::Waiting;
      break;
    case eyeplant_interfaces_msg_dds__TRAJECTORY_PLAYING:
      s.trajectory_state = TrajectoryState::Playing;
      break;
    case eyeplant_interfaces_msg_dds__TRAJECTORY_DONE:
      s.trajectory_state = TrajectoryState::Done;
      break;
    case eyeplant_interfaces_msg_dds__TRAJECTORY_ABORTED:
      s.trajectory_state = TrajectoryState::Aborted;
      break;
    case eyeplant_interfaces_msg_dds__TRAJECTORY_REFUSED:
      s.trajectory_state = TrajectoryState::Refused;
      break;
    default:
      throw std::invalid_argument("the bridge reports a trajectory state this client does not know (" +
                                  std::to_string(m.trajectory_state) + ")");
  }
  return s;
}

const char* trajectory_state_name(TrajectoryState s) {
  switch (s) {
    case TrajectoryState::None:
      return "none";
    case TrajectoryState::Waiting:
      return "waiting";
    case TrajectoryState::Playing:
      return "playing";
    case TrajectoryState::Done:
      return "done";
    case TrajectoryState::Aborted:
      return "aborted";
    case TrajectoryState::Refused:
      return "refused";
  }
  return "unknown";
}

MotorTrajectoryOut motor_trajectory_msg(const MotorTrajectory& t) {
  if (t.points.size() > kMaxTrajectoryPoints)
    throw std::invalid_argument("a trajectory holds at most " + std::to_string(kMaxTrajectoryPoints) + " points (" +
                                std::to_string(t.points.size()) + " given)");
  if (!t.feedback.empty() && t.feedback.size() != t.points.size())
    throw std::invalid_argument("a trajectory's feedback must be one per point (" + std::to_string(t.feedback.size()) +
                                " for " + std::to_string(t.points.size()) + " points)");
  MotorTrajectoryOut out;
  for (const Vec6& u : t.points) out.points.push_back(motor_msg(u));
  for (const MotorTrajectory::Feedback& f : t.feedback) out.feedback.push_back(feedback_msg(f.planned, f.k));
  out.msg.id = t.id;
  out.msg.first_sequence = t.first_sequence;
  out.msg.stamp_ns = t.stamp_ns;
  out.msg.lead_ms = t.lead_ms;
  out.msg.period_ms = t.period_ms;
  point(out.msg.points, out.points);
  point(out.msg.feedback, out.feedback);
  return out;
}

MotorTrajectory motor_trajectory_from(const MotorTrajectoryMsg& m) {
  MotorTrajectory t;
  t.id = m.id;
  t.first_sequence = m.first_sequence;
  t.stamp_ns = m.stamp_ns;
  t.lead_ms = m.lead_ms;
  t.period_ms = m.period_ms;
  t.points.reserve(m.points._length);
  each(m.points, [&](const MotorMsg& u) { t.points.push_back(motor_from(u)); });
  t.feedback.reserve(m.feedback._length);
  each(m.feedback, [&](const FeedbackMsg& p) {
    t.feedback.push_back({feedback_state_from(p), feedback_gain_from(p)});
  });
  return t;
}

RobotControlMsg robot_control_msg(RobotControl c, std::uint64_t sequence, std::int64_t stamp_ns) {
  return RobotControlMsg{robot_control_code(c), sequence, stamp_ns};
}

}  // namespace eyeplant::wire
