// One plan executed on a robot through the bridge: the robot brought to rest at the plan's start, the plan's
// commands streamed on its 1 ms clock, the measured states lined up with them, and the run measured as the
// physics run is (planners/execution.hpp), beside what went missing and how long commands took.
#pragma once

#include "bridge/robot_stream.hpp"
#include "planners/planner.hpp"

namespace eyeplant::bridge {

struct RobotRun {
  Trajectory measured;             // one sample per robot period from the first plan command on, t = 0 at its onset
  std::vector<Vec6> applied;       // the motor angles the robot reported over each of those periods
  SaccadeMetrics metrics;          // of the measured run toward the plan's goal
  double start_error_deg = 0.0;    // where the robot was when the plan began, against the plan's start
  std::size_t commands_sent = 0;
  std::size_t commands_missed = 0;  // plan commands no state shows the robot applied
  std::size_t states_missed = 0;    // gaps in the state sequence
  double robot_latency_p50_us = 0.0, robot_latency_p99_us = 0.0;  // command sent -> robot measured its effect
  double loop_latency_p50_us = 0.0, loop_latency_p99_us = 0.0;    // command sent -> that state received here
  double period_jitter_p99_us = 0.0;  // of our own command clock
};

// `plan` must be ok; `settle_ms` of the start pretension come first.
RobotRun run_on_robot(RobotStream& robot, const PlanRequest& request, const PlanResult& plan, int settle_ms);

}  // namespace eyeplant::bridge
