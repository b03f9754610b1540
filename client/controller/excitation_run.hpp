// Motor commands played on a robot through the bridge as trajectories on the bridge's clock (one after another, each
// checked whole by the bridge's safety layer), and the measured states recorded as `eyeplant bridge --record` records
// them, so that a recording made here and one made at the bridge are read alike (core/identify).
#pragma once

#include <functional>
#include <span>
#include <string>

#include "controller/robot_stream.hpp"

namespace eyeplant::controller {

struct PlayedRecording {
  std::string csv;        // kRecordHeader's columns; what the controller's side cannot know (mode) left empty
  std::size_t rows = 0;   // states recorded
  double played_s = 0.0;  // of the commands, confirmed played by the bridge
  std::string stopped;    // why it ended before the last command (empty: played whole)
};

// Plays `u` (one command per period of the bridge's `status`, its first where the motors are) in trajectories of at
// most `chunk` points, each sent once the one before is done. Each state is lined up with the command of its period:
// when the bridge plays the points, the one it sent, by its status while a trajectory plays (states published, points
// played; between two trajectories the motors keep the last point); when the robot plays them on its own clock
// (serial firmware, the status's robot_plays_trajectories), the one it reports its motors held. `progress(played_s,
// total_s)` is called about once a second. A bridge that aborts or refuses a trajectory, or sends no state for
// `silence`, ends the play: what was recorded is kept and `stopped` says why.
PlayedRecording play_and_record(RobotStream& robot, const wire::RobotStatusInfo& status, std::span<const Vec6> u,
                                const std::function<void(double, double)>& progress,
                                std::chrono::milliseconds silence = std::chrono::milliseconds(1000),
                                std::size_t chunk = 10000);

}  // namespace eyeplant::controller
