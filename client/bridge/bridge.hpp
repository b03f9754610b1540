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
#include "robot/emulated_robot.hpp"
#include "robot/safety.hpp"
#include "wire/robot_topics.hpp"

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

// The columns of a bridge recording, one row per period (and per extra measurement in a period).
extern const char* const kRecordHeader;
// A command as a recording's row states it: its sequence number and the motor angles it asked for.
struct RecordedCommand {
  std::uint64_t sequence = 0;
  Vec6 u = Vec6::Zero();
};
// Appends one row of a recording to `row`: the period (tick, t_ms), the bridge's mode (none: the writer cannot know
// it, an empty cell), the command taken (none: empty cells), the command sent to the motors, and the state measured
// (its sequence number; none: empty cells). The bridge's recorder and a recording made through the bridge
// (excitation_run.hpp) both write it, so that core/identify reads them alike.
void append_recording_row(std::string& row, std::uint64_t tick, double t_ms, std::optional<RobotMode> mode,
                          const RecordedCommand* cmd, const Vec6& out, std::uint64_t state_seq,
                          const RobotMeasurement* m);

// Runs until `stop` or options.seconds; throws with a sentence when it cannot start.
void run_bridge(const PlantModel& model, const BridgeOptions& options, const std::atomic<bool>& stop);

}  // namespace eyeplant::bridge
