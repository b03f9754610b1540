// One plan executed on a robot through the bridge: the robot brought to rest at the plan's start, the plan's
// commands streamed on its 1 ms clock, the measured states lined up with them, and the run measured as the
// physics run is (execution/execution.hpp), beside what went missing and how long commands took.
#pragma once

#include <string>

#include "controller/robot_stream.hpp"
#include "eyeplant/execution/saccade.hpp"

namespace eyeplant::controller {

// How a command stream fared: what went missing, how long commands took to act, how regular both clocks were.
struct Percentiles {
  double p50 = 0.0, p99 = 0.0, max = 0.0;
};
struct StreamStats {
  std::string delivery =
      "stream";  // or "trajectory": then the latencies are left at zero (the bridge times each point)
  std::size_t commands_sent = 0;
  std::size_t commands_missed = 0;  // commands no state shows the robot applied
  std::size_t states_missed = 0;    // gaps in the state sequence
  Percentiles robot_latency_us;     // command sent -> the robot measured its first period under it
  Percentiles loop_latency_us;      // command sent -> that state received here
  Percentiles send_jitter_us;       // our command clock: sent - scheduled
  Percentiles bridge_jitter_us;     // the bridge's clock: |interval between consecutive states - period|
};
StreamStats stream_stats(const std::vector<SentCommand>& sent, const std::vector<MeasuredState>& states,
                         double period_us = 1000.0);

struct RobotRun {
  // The measured run: one sample per robot period from the first plan command on, t = 0 at its onset, measured as
  // the physics run is (execution/execution.hpp), with the motor angles the robot reported over each period.
  Execution execution;
  double start_error_deg = 0.0;  // where the robot was when the plan began, against the plan's start
  StreamStats stream;            // of the plan's commands
  wire::RobotStatusInfo status;  // the bridge's once the trajectory was done (trajectory delivery)
};

// How the commands reach the robot: one trajectory the bridge plays on its own clock (the default), or the 1 kHz
// stream of our own clock (live use; a period's command lost to scheduling is lost).
enum class Delivery { Trajectory, Stream };

// `plan` must be ok; `settle_ms` of the start pretension come first. `feedback` (trajectory delivery only), empty
// or one per plan command (tracking_points of execution/saccade.hpp), has the bridge correct the plan by it; the settle
// is played open loop (gain zero). Throws with the bridge's sentence when it refuses or aborts the trajectory.
RobotRun run_on_robot(RobotStream& robot, const PlanRequest& request, const Plan& plan, int settle_ms,
                      Delivery delivery = Delivery::Trajectory,
                      std::span<const wire::MotorTrajectory::Feedback> feedback = {});

}  // namespace eyeplant::controller
