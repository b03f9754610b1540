// The bridge: a live loop at the robot's rate between the DDS robot streams and a robot eye. Each period it
// takes the newest motor command, passes it through the safety layer, sends it to the robot, publishes what
// the robot measured, and counts everything that went wrong; status goes out ten times a second and on every
// change of mode. Everything that crosses it can be recorded.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>

#include "bridge/feedback.hpp"
#include "eyeplant/robot/emulated_robot.hpp"
#include "eyeplant/robot/safety.hpp"
#include "eyeplant/wire/robot_topics.hpp"

namespace eyeplant::bridge {

struct BridgeOptions {
  std::string id = "bridge";
  std::string robot = "emulated";  // or serial:DEVICE
  double rate_hz = 1000.0;
  SafetyLimits limits;      // period_ms follows rate_hz
  FeedbackLimits feedback;  // of trajectories that carry gains (u_min, u_max, period_s follow limits)
  EmulatedRobotOptions emulated;
  int link_timeout_ms = 100;  // a robot that sends nothing this long is a fault
  std::string record;         // CSV of every period (empty: none)
  double seconds = 0.0;       // run this long; 0: until stopped
  bool realtime = false;      // ask for SCHED_FIFO and locked memory (a warning when refused)
  dds_domainid_t domain = 42;
  std::string dds_config;
};

// Runs until `stop` or options.seconds; throws with a sentence when it cannot start.
void run_bridge(const PlantModel& model, const BridgeOptions& options, const std::atomic<bool>& stop);

}  // namespace eyeplant::bridge
