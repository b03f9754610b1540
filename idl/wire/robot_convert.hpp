// The robot streams' messages (motor command, eye state, robot status, robot control) to and from core types.
// Modes and control commands map by name, explicitly, never by casting a number.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "eyeplant/linearize/tracking_feedback.hpp"
#include "eyeplant/robot/emulated_robot.hpp"
#include "eyeplant/robot/safety.hpp"
#include "eyeplant/wire/robot_topics.hpp"

namespace eyeplant::wire {

int32_t robot_mode_code(RobotMode m);
// A code from the wire; empty for one this side does not know.
std::optional<RobotMode> robot_mode_from(int32_t code);

enum class RobotControl { EmergencyStop, Reset, Hold };
int32_t robot_control_code(RobotControl c);
std::optional<RobotControl> robot_control_from(int32_t code);

MotorCommandMsg motor_command_msg(std::uint64_t sequence, std::int64_t stamp_ns, const Vec6& u);
Vec6 motor_command_u(const MotorCommandMsg& m);

// A state as the robot measured it and the bridge stamped it.
struct EyeState {
  std::uint64_t sequence = 0, command_sequence = 0;
  std::int64_t stamp_ns = 0, command_stamp_ns = 0;
  Vec3 r = Vec3::Zero(), w = Vec3::Zero();
  Vec6 motor = Vec6::Zero(), tension = Vec6::Zero();
  bool has_tension = false;
};
EyeStateMsg eye_state_msg(std::uint64_t sequence, std::int64_t stamp_ns, const RobotMeasurement& m);
EyeState eye_state_from(const EyeStateMsg& m);

// What the motors follow, and where a trajectory is (the status's control and trajectory_state).
enum class RobotControlSource { Stream, Trajectory };
enum class TrajectoryState { None, Waiting, Playing, Done, Aborted, Refused };
const char* trajectory_state_name(TrajectoryState s);
// Whether the trajectory playing is corrected by feedback (the status's feedback_state).
enum class FeedbackState { None, On, OpenLoop };

struct RobotStatusInfo {
  std::string bridge_id, robot, fault;
  RobotMode mode = RobotMode::Hold;
  double u_min = 0.0, u_max = 0.0, max_slew = 0.0, rate_hz = 0.0;
  int32_t hold_timeout_ms = 0;
  Vec6 hold = Vec6::Zero();
  std::uint64_t ticks = 0, commands_received = 0, commands_missed = 0, commands_late = 0, commands_rejected = 0,
                range_clamps = 0, slew_clamps = 0, holds = 0, states_published = 0, states_missed = 0,
                frames_rejected = 0, overruns = 0, deadline_missed = 0;
  RobotControlSource control = RobotControlSource::Stream;
  std::uint64_t trajectory_id = 0, trajectory_point = 0, trajectory_points_late = 0, stream_commands_ignored = 0,
                trajectory_underruns = 0;
  bool robot_plays_trajectories = false;  // on its own clock (serial firmware): the bridge does not time the points
  TrajectoryState trajectory_state = TrajectoryState::None;
  std::string trajectory_message;
  FeedbackState feedback_state = FeedbackState::None;
  std::uint64_t feedback_points = 0, feedback_clips = 0, feedback_dropped = 0;
  std::string feedback_message;
};
RobotStatusMsg robot_status_msg(const RobotStatusInfo& s);
// Throws std::invalid_argument for a mode this side does not know (a newer bridge's).
RobotStatusInfo robot_status_from(const RobotStatusMsg& m);

RobotControlMsg robot_control_msg(RobotControl c, std::uint64_t sequence, std::int64_t stamp_ns);

// A trajectory: point k is applied in the k-th period from its start and reported as command first_sequence + k.
struct MotorTrajectory {
  std::uint64_t id = 0, first_sequence = 0;
  std::int64_t stamp_ns = 0;
  int32_t lead_ms = 0;
  double period_ms = 1.0;
  std::vector<Vec6> points;
  // empty: open loop; else one per point, the state planned at it and the gain (linearize/tracking_feedback.hpp)
  using Feedback = TrackingPoint;
  std::vector<Feedback> feedback;
};
inline constexpr std::size_t kMaxTrajectoryPoints = 20000;
struct MotorTrajectoryOut {
  MotorTrajectoryMsg msg{};
  std::vector<eyeplant_interfaces_srv_dds__MotorAngles> points;
  std::vector<eyeplant_interfaces_srv_dds__FeedbackPoint> feedback;
  MotorTrajectoryOut() = default;
  MotorTrajectoryOut(MotorTrajectoryOut&&) = default;
  MotorTrajectoryOut(const MotorTrajectoryOut&) = delete;
};
// Throws std::invalid_argument beyond kMaxTrajectoryPoints points, or for feedback that is neither empty nor one per
// point.
MotorTrajectoryOut motor_trajectory_msg(const MotorTrajectory& t);
MotorTrajectory motor_trajectory_from(const MotorTrajectoryMsg& m);

}  // namespace eyeplant::wire
