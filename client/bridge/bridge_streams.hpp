// The bridge's side of the DDS robot streams (wire/robot_topics.hpp): the newest motor command (keep last 1; gaps in
// its sequence counted as missed, old stamps as late), control (emergency stop, reset, hold) and trajectories in,
// measured states and the bridge's status out.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "eyeplant/wire/reader_writer.hpp"
#include "eyeplant/wire/robot_convert.hpp"
#include "eyeplant/wire/robot_topics.hpp"

namespace eyeplant::bridge {

struct CommandCounts {
  std::uint64_t received = 0, missed = 0, late = 0, states = 0;
};

class BridgeStreams {
 public:
  BridgeStreams(dds_domainid_t domain, const std::string& dds_config);

  // The newest command into `cmd` (false: none came this period); `late_ns`: older than this is late.
  bool take_command(wire::MotorCommandMsg& cmd, std::int64_t late_ns);
  // The stream's sequence numbers up to `last` are used up (by a trajectory's points): no gap after them.
  void sequence_used_up_to(std::uint64_t last) { last_seq_ = last; }
  // Every control message since the last call, an unknown one as an emergency stop (the safe side).
  void take_control(const std::function<void(wire::RobotControl)>& each);
  void take_trajectories(const std::function<void(wire::MotorTrajectory)>& each);
  // Publishes each measurement; returns the sequence number of the last one published.
  std::uint64_t publish_states(const std::vector<RobotMeasurement>& got);
  // Adds the counts and the command reader's missed deadlines to `s`, and publishes it.
  void publish_status(wire::RobotStatusInfo& s);
  const CommandCounts& counts() const { return c_; }

 private:
  wire::Participant participant_;
  wire::RobotTopics topics_;
  wire::Reader<wire::MotorCommandMsg> cmd_reader_;
  wire::Writer<wire::EyeStateMsg> state_writer_;
  wire::Writer<wire::RobotStatusMsg> status_writer_;
  wire::Reader<wire::RobotControlMsg> control_reader_;
  wire::Reader<wire::MotorTrajectoryMsg> traj_reader_;
  CommandCounts c_;
  std::uint64_t last_seq_ = 0, state_seq_ = 0;
  dds_instance_handle_t last_writer_ = 0;
};

}  // namespace eyeplant::bridge
