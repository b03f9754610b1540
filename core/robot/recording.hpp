// A bridge recording (`eyeplant bridge --record`, and identify's own through the bridge): one CSV row per period
// and per extra measurement in a period. The bridge's recorder and the controller's side write it with one
// function, and core/identify reads it (identification_data.hpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "eyeplant/robot/emulated_robot.hpp"
#include "eyeplant/robot/safety.hpp"

namespace eyeplant {

// The columns of a recording.
extern const char* const kRecordHeader;

// A command as a recording's row states it: its sequence number and the motor angles it asked for.
struct RecordedCommand {
  std::uint64_t sequence = 0;
  Vec6 u = Vec6::Zero();
};

// Appends one row to `row`: the period (tick, t_ms), the bridge's mode (none: the writer cannot know it, an empty
// cell), the command taken (none: empty cells), the command sent to the motors, and the state measured (its
// sequence number; none: empty cells).
void append_recording_row(std::string& row, std::uint64_t tick, double t_ms, std::optional<RobotMode> mode,
                          const RecordedCommand* cmd, const Vec6& out, std::uint64_t state_seq,
                          const RobotMeasurement* m);

}  // namespace eyeplant
