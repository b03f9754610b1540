// The robot's side of a serial trajectory (serial_frame.hpp, 021): chunks buffered in order, played one point per
// period of the robot's own clock, `lead` periods after point 0 came; a motor command aborts a trajectory waiting or
// playing. The emulated firmware (`eyeplant robot-firmware`) plays with it; a real firmware does the same in C.
#pragma once

#include <optional>
#include <vector>

#include "bridge/serial_frame.hpp"
#include "eyeplant/robot/emulated_robot.hpp"

namespace eyeplant::bridge {

class TrajectoryPlayer {
 public:
  TrajectoryPlayer() : ring_(kTrajectoryBuffer) {}
  void take(const ChunkFrame& c);
  void command_came();
  // This period: the point to apply now, if one is due (none while waiting, after the end, or in an underrun, when
  // the motors keep the last one).
  std::optional<RobotCommand> tick();
  ReportFrame report() const;
  bool active() const { return state_ == ReportFrame::Waiting || state_ == ReportFrame::Playing; }

  struct Totals {
    std::uint64_t trajectories = 0, points = 0, underruns = 0, aborted = 0, chunks_dropped = 0;
  };
  const Totals& totals() const { return totals_; }

 private:
  std::vector<Vec6> ring_;
  std::uint32_t id_ = 0, first_sequence_ = 0, total_ = 0, received_ = 0, played_ = 0, underruns_ = 0;
  std::uint16_t lead_ = 0, waited_ = 0;
  ReportFrame::State state_ = ReportFrame::None;
  Totals totals_;
};

}  // namespace eyeplant::bridge
