// The bridge's safety layer between a command stream and the motors of a robot eye: every command clamped to
// the motor range and the slew rate; when commands stop for longer than the hold timeout, the motors go to
// the pretension hold; an emergency stop takes them there from the next period on and keeps them there until
// a reset. Every clamp and hold is counted. One instance per robot, advanced once per period.
#pragma once

#include <cstdint>

#include "eyeplant/common/types.hpp"

namespace eyeplant {

struct SafetyLimits {
  // Defaults that let every plan through: the pretension alone reaches 5.6 rad at the corners of the goal range
  // and linear-route plans 6.8 rad (the seeds' [0, 3] rad is the range of their random training commands, not a
  // limit of the plant); the planners step a motor by up to 1.0 rad in one 1 ms period (the linear route's pulse
  // onset; the NARX route 0.46 rad). A robot's own limits go here instead.
  double u_min = 0.0, u_max = 8.0;  // rad
  double max_slew = 1500.0;         // rad/s
  int hold_timeout_ms = 100;
  double period_ms = 1.0;
};

enum class RobotMode : int { Running = 0, Hold = 1, Estop = 2, Fault = 3 };
const char* robot_mode_name(RobotMode m);

struct SafetyCounters {
  std::uint64_t range_clamps = 0, slew_clamps = 0, holds = 0, rejected = 0;  // rejected: non-finite commands
};

class SafetyFilter {
 public:
  // Starts in Hold with the motors at `hold`.
  SafetyFilter(const SafetyLimits& limits, const Vec6& hold);

  // One period at time now_ms; `command` is the newest command that arrived since the last period, or null.
  // Returns the motor angles to send.
  const Vec6& update(double now_ms, const Vec6* command);

  void emergency_stop();       // acts in the next update
  void reset();                // leaves an emergency stop for the hold
  void hold_now();             // to the hold until the next command
  void set_fault(bool fault);  // the robot link failed: to the hold, commands ignored, until cleared

  RobotMode mode() const { return mode_; }
  const Vec6& output() const { return out_; }
  const Vec6& hold() const { return hold_; }
  const SafetyLimits& limits() const { return limits_; }
  const SafetyCounters& counters() const { return counters_; }

 private:
  void enter_hold();

  SafetyLimits limits_;
  Vec6 hold_, target_, out_;
  RobotMode mode_ = RobotMode::Hold;
  bool estop_ = false, fault_ = false;
  double last_command_ms_ = 0.0;
  SafetyCounters counters_;
};

}  // namespace eyeplant
