#include "eyeplant/robot/recording.hpp"

#include <cstdio>

namespace eyeplant {

const char* const kRecordHeader =
    "tick,t_ms,mode,cmd_seq,cmd_u_IR,cmd_u_MR,cmd_u_SR,cmd_u_LR,cmd_u_IO,cmd_u_SO,out_u_IR,out_u_MR,out_u_SR,out_u_LR,"
    "out_u_IO,out_u_SO,"
    "state_seq,robot_t_ms,r_x,r_y,r_z,w_x,w_y,w_z,motor_IR,motor_MR,motor_SR,motor_LR,motor_IO,motor_SO,T_IR,T_MR,T_SR,"
    "T_LR,T_IO,T_SO,"
    "applied_seq";

void append_recording_row(std::string& row, std::uint64_t tick, double t_ms, std::optional<RobotMode> mode,
                          const RecordedCommand* cmd, const Vec6& out, std::uint64_t state_seq,
                          const RobotMeasurement* m) {
  char buf[64];
  auto put = [&](const char* fmt, auto v) {
    std::snprintf(buf, sizeof buf, fmt, v);
    row += buf;
  };
  put("%llu", static_cast<unsigned long long>(tick));
  put(",%.3f,", t_ms);
  if (mode) put("%d", static_cast<int>(*mode));
  row += ',';
  if (cmd) {
    put("%llu", static_cast<unsigned long long>(cmd->sequence));
    for (int i = 0; i < kCables; ++i) put(",%.10g", cmd->u(i));
  } else {
    row += ",,,,,,";
  }
  for (int i = 0; i < kCables; ++i) put(",%.10g", out(i));
  if (!m) {
    row += ",,,,,,,,,,,,,,,,,,,,,\n";
    return;
  }
  put(",%llu", static_cast<unsigned long long>(state_seq));
  put(",%.3f", m->t_ms);
  for (int i = 0; i < 3; ++i) put(",%.12g", m->r(i));
  for (int i = 0; i < 3; ++i) put(",%.12g", m->w(i));
  for (int i = 0; i < kCables; ++i) put(",%.10g", m->motor(i));
  for (int i = 0; i < kCables; ++i) put(",%.10g", m->tension(i));
  put(",%llu\n", static_cast<unsigned long long>(m->command_sequence));
}

}  // namespace eyeplant
