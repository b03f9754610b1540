// What the bridge talks to: a robot eye behind one small interface, one exchange per period.
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bridge/serial_frame.hpp"
#include "bridge/serial_port.hpp"
#include "eyeplant/robot/emulated_robot.hpp"

namespace eyeplant::bridge {

// A checked trajectory for a robot that plays it on its own clock; point k is reported as command first_sequence + k.
struct RobotTrajectory {
  std::uint64_t first_sequence = 0;
  std::int64_t stamp_ns = 0;
  std::uint16_t lead_periods = 0;
  std::vector<Vec6> points;
};
// What the robot reports of the trajectory it was given (known: it has reported on this one).
struct TrajectoryProgress {
  bool known = false;
  std::uint32_t received = 0, played = 0, underruns = 0;
  ReportFrame::State state = ReportFrame::None;
};

class RobotTransport {
 public:
  virtual ~RobotTransport() = default;
  virtual std::string name() const = 0;
  // The motor angles for the coming period. Throws std::runtime_error when the robot fails (e.g. a runaway).
  virtual void send(const RobotCommand& c) = 0;
  // Appends the measurements that arrived since the last call.
  virtual void receive(std::vector<RobotMeasurement>& out) = 0;
  virtual std::uint64_t frames_rejected() const { return 0; }

  // A robot that plays trajectories itself (the serial firmware): the bridge hands it the trajectory, then calls
  // pump() instead of send() each period while it plays, and stop_trajectory() when it aborts one (its next send()
  // aborts it on the robot too).
  virtual bool plays_trajectories() const { return false; }
  virtual void start_trajectory(RobotTrajectory) {}
  virtual void pump() {}
  virtual void stop_trajectory() {}
  virtual TrajectoryProgress progress() const { return {}; }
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
  bool plays_trajectories() const override { return true; }
  void start_trajectory(RobotTrajectory t) override;
  // Sends the next chunks, at most kChunksPerPeriod, as far as the robot's buffer has room by its last report; when the
  // robot has received nothing more for kStallPeriods periods while more was sent (a chunk lost on the line), from
  // there again (the robot drops what does not follow what it has).
  void pump() override;
  void stop_trajectory() override { traj_.reset(); }
  TrajectoryProgress progress() const override { return progress_; }
  static constexpr std::size_t kChunksPerPeriod = 4;
  static constexpr std::uint32_t kStallPeriods = 5;

 private:
  SerialPort& line();  // the open line, reopened when due; throws while it is down
  void write(const FrameBytes& bytes, std::size_t n);
  void take_report(const ReportFrame& r);

  std::string device_;
  std::unique_ptr<SerialPort> port_;
  std::chrono::steady_clock::time_point next_attempt_{};
  FrameParser parser_;
  std::uint64_t rejected_before_ = 0;  // by the parsers of earlier connections
  std::uint32_t frame_sequence_ = 0;
  std::uint64_t last_command_sequence_ = 0;
  std::array<std::int64_t, 4096> stamps_{};  // stream stamps by command sequence modulo 4096
  std::optional<RobotTrajectory> traj_;
  std::uint32_t traj_id_ = 0, next_point_ = 0, stalls_ = 0, received_at_last_pump_ = 0;
  TrajectoryProgress progress_;
};

// "emulated" or "serial:DEVICE".
std::unique_ptr<RobotTransport> make_transport(const std::string& robot, const PlantModel& model,
                                               const EmulatedRobotOptions& o, const Vec6& hold);

}  // namespace eyeplant::bridge
