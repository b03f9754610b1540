#include "bridge/bridge_streams.hpp"

namespace eyeplant::bridge {

BridgeStreams::BridgeStreams(dds_domainid_t domain, const std::string& dds_config)
    : participant_(domain, dds_config), topics_(participant_.get()) {
  wire::Qos stream, status_q, control_q;
  wire::set_stream_qos(stream.get());
  wire::set_robot_status_qos(status_q.get(), 2000);
  wire::set_robot_control_qos(control_q.get());
  const dds_entity_t p = participant_.get();
  cmd_reader_ = {p, topics_.command, stream, "creating the motor-command reader"};
  state_writer_ = {p, topics_.state, stream, "creating the eye-state writer"};
  status_writer_ = {p, topics_.status, status_q, "creating the robot-status writer"};
  control_reader_ = {p, topics_.control, control_q, "creating the robot-control reader"};
  traj_reader_ = {p, topics_.trajectory, control_q, "creating the trajectory reader"};
}

bool BridgeStreams::take_command(wire::MotorCommandMsg& cmd, std::int64_t late_ns) {
  bool have = false;
  cmd_reader_.take_each([&](const wire::MotorCommandMsg& m, const dds_sample_info_t& info) {
    if (!info.valid_data) return;
    have = true;
    ++c_.received;
    if (info.publication_handle != last_writer_) last_seq_ = 0;  // a new controller: its own sequence
    last_writer_ = info.publication_handle;
    if (last_seq_ > 0 && m.sequence_number > last_seq_ + 1) c_.missed += m.sequence_number - last_seq_ - 1;
    last_seq_ = m.sequence_number;
    if (wire::now_ns() - m.stamp_ns > late_ns) ++c_.late;
    cmd = m;
  });
  return have;
}

void BridgeStreams::take_control(const std::function<void(wire::RobotControl)>& each) {
  control_reader_.take_each([&](const wire::RobotControlMsg& m, const dds_sample_info_t& info) {
    if (info.valid_data) each(wire::robot_control_from(m.command).value_or(wire::RobotControl::EmergencyStop));
  });
}

void BridgeStreams::take_trajectories(const std::function<void(wire::MotorTrajectory)>& each) {
  traj_reader_.take_each([&](const wire::MotorTrajectoryMsg& m, const dds_sample_info_t& info) {
    if (info.valid_data) each(wire::motor_trajectory_from(m));
  });
}

std::uint64_t BridgeStreams::publish_states(const std::vector<RobotMeasurement>& got) {
  for (const RobotMeasurement& m : got) {
    state_writer_.write(wire::eye_state_msg(++state_seq_, wire::now_ns(), m));
    ++c_.states;
  }
  return state_seq_;
}

void BridgeStreams::publish_status(wire::RobotStatusInfo& s) {
  s.commands_received = c_.received;
  s.commands_missed = c_.missed;
  s.commands_late = c_.late;
  s.states_published = c_.states;
  dds_requested_deadline_missed_status_t dl{};
  dds_get_requested_deadline_missed_status(cmd_reader_.get(), &dl);
  s.deadline_missed = dl.total_count;
  status_writer_.write(wire::robot_status_msg(s));
}

}  // namespace eyeplant::bridge
