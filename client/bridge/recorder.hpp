// The bridge's recording (`eyeplant bridge --record FILE`): every period's row of robot/recording.hpp to a file,
// buffered, with no allocation per period once its line has grown.
#pragma once

#include <cstdio>
#include <string>

#include "eyeplant/robot/recording.hpp"
#include "eyeplant/wire/robot_convert.hpp"

namespace eyeplant::bridge {

class Recorder {
 public:
  explicit Recorder(const std::string& path);  // empty: records nothing
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;
  explicit operator bool() const { return f_ != nullptr; }
  void row(std::uint64_t tick, double t_ms, RobotMode mode, const wire::MotorCommandMsg* cmd, const Vec6& out,
           std::uint64_t state_seq, const RobotMeasurement* m);

 private:
  std::FILE* f_ = nullptr;
  std::string line_;
  RecordedCommand cmd_;
};

}  // namespace eyeplant::bridge
