// The bridge's side of a trajectory (wire::MotorTrajectory): checked whole before its first point, waiting for its
// lead, played one point per period of the bridge's clock (corrected by its feedback gains, feedback.hpp), done (its
// last point kept until a stream command takes over), or refused / aborted with why. A robot that plays trajectories
// from its own buffer (the serial firmware's trajectory_player.hpp) is handed it whole and followed by the point it
// reports applied. A newer trajectory preempts the current one. The state and counts go out on the bridge's status.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "bridge/feedback.hpp"
#include "bridge/transport.hpp"
#include "eyeplant/robot/safety.hpp"

namespace eyeplant::bridge {

class TrajectoryRun {
 public:
  TrajectoryRun(const SafetyLimits& limits, const FeedbackLimits& feedback, RobotTransport& robot)
      : limits_(limits), feedback_(feedback), robot_(robot) {}

  // Takes t at now_ns, the motors at `motors` in `mode`: refused with why (and the one playing stopped; the motors
  // keep their last command until the hold timeout brings the hold), or waiting for its lead. Returns, when taken,
  // the last of the stream's sequence numbers its points use up.
  std::optional<std::uint64_t> take(wire::MotorTrajectory t, RobotMode mode, const Vec6& motors, std::int64_t now_ns);
  // Ends a trajectory waiting or playing, saying why on the status.
  void abort(const std::string& why);

  // A trajectory has the motors (waiting, playing, or done and not yet taken over by the stream).
  bool has_control() const { return control_ == wire::RobotControlSource::Trajectory && traj_.has_value(); }
  // A stream command came while it has control: once done the stream takes over; before, it is ignored and counted.
  void stream_command_came();
  // This period's point (at tick_ns; late: the period woke late), corrected by the feedback from `newest` (the newest
  // measurement, or null): false while waiting, or while a robot that plays it has reported none applied.
  bool next(std::int64_t tick_ns, bool late, const RobotMeasurement* newest, Vec6& u, wire::MotorCommandMsg& cmd);
  // The robot plays it from its own buffer now: the bridge pumps rather than sends commands.
  bool robot_playing() const;

  // Whether the status should go out now (a change of state or of the feedback's), and clears it.
  bool take_changed() { return std::exchange(changed_, false); }
  void fill(wire::RobotStatusInfo& s) const;
  const TrajectoryFeedback& feedback() const { return feedback_; }

 private:
  std::string violation(const wire::MotorTrajectory& t, RobotMode mode, const Vec6& motors) const;
  bool robot_played(Vec6& u, wire::MotorCommandMsg& cmd);
  void point(std::size_t k, Vec6& u, wire::MotorCommandMsg& cmd) const;

  const SafetyLimits& limits_;
  TrajectoryFeedback feedback_;
  RobotTransport& robot_;
  std::optional<wire::MotorTrajectory> traj_;
  wire::RobotControlSource control_ = wire::RobotControlSource::Stream;
  wire::TrajectoryState state_ = wire::TrajectoryState::None;
  std::string msg_;
  std::size_t point_ = 0;
  std::int64_t start_ns_ = 0;
  std::uint64_t id_ = 0, late_ = 0, ignored_ = 0, underruns_ = 0, underruns_before_ = 0;
  bool changed_ = false;
};

}  // namespace eyeplant::bridge
