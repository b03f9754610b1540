// What the bridge talks to: a robot eye behind one small interface, one exchange per period.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "bridge/serial_frame.hpp"
#include "bridge/serial_port.hpp"
#include "robot/emulated_robot.hpp"

namespace eyeplant::bridge {

class RobotTransport {
 public:
  virtual ~RobotTransport() = default;
  virtual std::string name() const = 0;
  // The motor angles for the coming period. Throws std::runtime_error when the robot fails (e.g. a runaway).
  virtual void send(const RobotCommand& c) = 0;
  // Appends the measurements that arrived since the last call.
  virtual void receive(std::vector<RobotMeasurement>& out) = 0;
  virtual std::uint64_t frames_rejected() const { return 0; }
};

// The emulated robot in process: each command advances it one period and yields its measurement.
class EmulatedTransport : public RobotTransport {
 public:
  EmulatedTransport(const PlantModel& model, const EmulatedRobotOptions& o, const Vec6& hold);
  std::string name() const override { return "emulated"; }
  void send(const RobotCommand& c) override;
  void receive(std::vector<RobotMeasurement>& out) override;

 private:
  EmulatedRobot robot_;
  RobotMeasurement pending_;
  bool has_pending_ = false;
};

// A robot on a serial line that speaks the framing of serial_frame.hpp. A line that fails is closed and opened
// again every half second (a robot restarted, a cable plugged back); meanwhile send() throws, which the bridge
// reports as a fault.
class SerialTransport : public RobotTransport {
 public:
  explicit SerialTransport(const std::string& device);
  std::string name() const override { return "serial:" + device_; }
  void send(const RobotCommand& c) override;
  void receive(std::vector<RobotMeasurement>& out) override;
  std::uint64_t frames_rejected() const override { return rejected_before_ + parser_.counters().rejected(); }

 private:
  SerialPort& line();  // the open line, reopened when due; throws while it is down

  std::string device_;
  std::unique_ptr<SerialPort> port_;
  std::chrono::steady_clock::time_point next_attempt_{};
  FrameParser parser_;
  std::uint64_t rejected_before_ = 0;  // by the parsers of earlier connections
  std::uint32_t frame_sequence_ = 0;
  std::uint64_t last_command_sequence_ = 0;
  std::array<std::int64_t, 4096> stamps_{};  // stream stamps by command sequence modulo 4096
};

// "emulated" or "serial:DEVICE".
std::unique_ptr<RobotTransport> make_transport(const std::string& robot, const PlantModel& model, const EmulatedRobotOptions& o,
                                               const Vec6& hold);

}  // namespace eyeplant::bridge
