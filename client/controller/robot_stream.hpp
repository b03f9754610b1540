// The controller's side of the robot streams (what `eyeplant execute` and the benchmark use): a bridge found
// through its status, motor commands streamed on a 1 kHz clock of our own, and every eye state that comes back
// taken as it arrives on a thread of its own, so none is lost to the keep-last-1 history.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <span>
#include <thread>
#include <vector>

#include "eyeplant/common/types.hpp"
#include "eyeplant/wire/reader_writer.hpp"
#include "eyeplant/wire/robot_convert.hpp"

namespace eyeplant::controller {

// A state from the bridge, and when it arrived here.
struct MeasuredState : wire::EyeState {
  std::int64_t received_ns = 0;
};

struct SentCommand {
  std::uint64_t sequence = 0;
  std::int64_t stamp_ns = 0;
  std::int64_t scheduled_ns = 0;  // on our clock (CLOCK_MONOTONIC), for the period jitter
  std::int64_t sent_mono_ns = 0;
};

class RobotStream {
 public:
  RobotStream(dds_domainid_t domain, const std::string& dds_config);
  ~RobotStream();
  RobotStream(const RobotStream&) = delete;
  RobotStream& operator=(const RobotStream&) = delete;

  // The bridge's newest status, waiting up to `timeout` for one and for the command stream to match it.
  // Throws with a sentence when no bridge answers.
  wire::RobotStatusInfo wait_for_bridge(std::chrono::milliseconds timeout);
  std::optional<wire::RobotStatusInfo> status();

  // Streams `u`, one command per period of `period` on our own clock; returns what was sent. When the bridge's
  // states are arriving, the clock is phase-locked to its periods: each command goes out half a period after
  // the bridge's tick, as far as can be from the instant the bridge takes the newest command, so that clock
  // jitter on either side does not put two commands (one lost) or none into one period.
  std::vector<SentCommand> stream(std::span<const Vec6> u,
                                  std::chrono::microseconds period = std::chrono::microseconds(1000));
  void control(wire::RobotControl command);

  // Sends `points` as one trajectory for the bridge to play on its own clock, its first point `lead` after the
  // bridge receives it; returns its points as the commands they are reported under (sequence numbers continue the
  // stream's). `feedback`, empty or one per point, has the bridge correct each point by it (closed loop).
  // wait_for_trajectory: the status once the last one sent is done, aborted or refused.
  std::vector<SentCommand> send_trajectory(std::span<const Vec6> points,
                                           std::span<const wire::MotorTrajectory::Feedback> feedback = {},
                                           std::chrono::milliseconds lead = std::chrono::milliseconds(20),
                                           double period_ms = 1.0);
  wire::RobotStatusInfo wait_for_trajectory(std::chrono::milliseconds timeout);
  std::uint64_t last_trajectory_id() const { return last_trajectory_; }  // as the bridge's status names it

  // Every state received since the last call (in arrival order).
  std::vector<MeasuredState> take_states();

 private:
  void receive_loop();

  wire::Participant participant_;
  wire::RobotTopics topics_;
  wire::Writer<wire::MotorCommandMsg> cmd_writer_;
  wire::Reader<wire::EyeStateMsg> state_reader_;
  wire::Entity read_cond_;
  wire::Reader<wire::RobotStatusMsg> status_reader_;
  wire::Writer<wire::RobotControlMsg> control_writer_;
  wire::Writer<wire::MotorTrajectoryMsg> traj_writer_;
  wire::Entity waitset_, guard_;
  std::uint64_t next_sequence_ = 1, control_sequence_ = 1, next_trajectory_ = 1, last_trajectory_ = 0;
  std::mutex mu_;
  std::vector<MeasuredState> states_;
  std::array<std::int64_t, 32> recent_stamps_{};  // of the newest states, CLOCK_REALTIME
  std::size_t recent_count_ = 0;
  std::atomic<bool> stop_{false};
  std::thread receiver_;
};

}  // namespace eyeplant::controller
