#include "bridge/recorder.hpp"

#include <stdexcept>

namespace eyeplant::bridge {

Recorder::Recorder(const std::string& path) {
  if (path.empty()) return;
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw std::runtime_error("cannot write the recording '" + path + "'");
  std::setvbuf(f_, nullptr, _IOFBF, 1 << 20);
  std::fprintf(f_, "%s\n", kRecordHeader);
}

Recorder::~Recorder() {
  if (f_) std::fclose(f_);
}

void Recorder::row(std::uint64_t tick, double t_ms, RobotMode mode, const wire::MotorCommandMsg* cmd, const Vec6& out,
                   std::uint64_t state_seq, const RobotMeasurement* m) {
  line_.clear();
  if (cmd) cmd_.sequence = cmd->sequence_number, cmd_.u = Eigen::Map<const Vec6>(cmd->u);
  append_recording_row(line_, tick, t_ms, mode, cmd ? &cmd_ : nullptr, out, state_seq, m);
  std::fwrite(line_.data(), 1, line_.size(), f_);
}

}  // namespace eyeplant::bridge
