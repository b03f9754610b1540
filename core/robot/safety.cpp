#include "eyeplant/robot/safety.hpp"

#include <cmath>
#include <stdexcept>

namespace eyeplant {

const char* robot_mode_name(RobotMode m) {
  switch (m) {
    case RobotMode::Running:
      return "running";
    case RobotMode::Hold:
      return "hold";
    case RobotMode::Estop:
      return "emergency stop";
    case RobotMode::Fault:
      return "fault";
  }
  return "unknown";
}

SafetyFilter::SafetyFilter(const SafetyLimits& limits, const Vec6& hold)
    : limits_(limits), hold_(hold), target_(hold), out_(hold) {
  if (!(limits.u_min < limits.u_max) || !(limits.max_slew > 0.0) || limits.hold_timeout_ms <= 0 ||
      !(limits.period_ms > 0.0))
    throw std::invalid_argument("safety limits: need u_min < u_max, a positive slew rate, hold timeout and period");
  if (!hold.allFinite() || (hold.array() < limits.u_min).any() || (hold.array() > limits.u_max).any())
    throw std::invalid_argument("safety limits: the hold lies outside the motor range");
}

void SafetyFilter::enter_hold() {
  if (mode_ == RobotMode::Running) ++counters_.holds;
  mode_ = RobotMode::Hold;
}

const Vec6& SafetyFilter::update(double now_ms, const Vec6* command) {
  if (command && !command->allFinite()) {
    ++counters_.rejected;
    command = nullptr;
  }
  if (estop_) {
    mode_ = RobotMode::Estop;
  } else if (fault_) {
    mode_ = RobotMode::Fault;
  } else if (command) {
    last_command_ms_ = now_ms;
    mode_ = RobotMode::Running;
    const Vec6 clamped = command->cwiseMax(limits_.u_min).cwiseMin(limits_.u_max);
    if (clamped != *command) ++counters_.range_clamps;
    target_ = clamped;
  } else if (mode_ == RobotMode::Running && now_ms - last_command_ms_ > limits_.hold_timeout_ms) {
    enter_hold();
  }
  const Vec6& target = mode_ == RobotMode::Running ? target_ : hold_;
  const double step = limits_.max_slew * limits_.period_ms * 1e-3;
  const Vec6 delta = (target - out_).cwiseMax(-step).cwiseMin(step);
  if (mode_ == RobotMode::Running && delta != target - out_) ++counters_.slew_clamps;
  out_ += delta;
  return out_;
}

void SafetyFilter::emergency_stop() {
  if (mode_ == RobotMode::Running) ++counters_.holds;
  estop_ = true;
  mode_ = RobotMode::Estop;
}

void SafetyFilter::reset() {
  if (!estop_) return;
  estop_ = false;
  mode_ = fault_ ? RobotMode::Fault : RobotMode::Hold;
}

void SafetyFilter::hold_now() {
  if (mode_ == RobotMode::Running) enter_hold();
}

void SafetyFilter::set_fault(bool fault) {
  if (fault == fault_) return;
  fault_ = fault;
  if (estop_) return;
  if (fault && mode_ == RobotMode::Running) ++counters_.holds;
  mode_ = fault ? RobotMode::Fault : RobotMode::Hold;
}

}  // namespace eyeplant
