// A saccade: a plan joined with the run that executed it, on the physics (execute_plan) or on a robot (the
// bridge's robot_run). The plan stays what the planner returned; the run is measured on its own.
#pragma once

#include "planners/execution.hpp"
#include "planners/planner.hpp"

namespace eyeplant {

struct Saccade {
  Plan plan;
  Execution execution;
  PlanStatus status = PlanStatus::Ok;  // the plan's, or out_of_range / solver_failed when its run stopped early
  std::string message;
  double prediction_error_deg = 0.0;  // the planner's model against the run at sample plan.predicted_at
  bool ok() const { return status == PlanStatus::Ok; }
  // The commands that drove the run: what the robot applied, or the plan's on the physics.
  const std::vector<Vec6>& driving_commands() const {
    return execution.applied.empty() ? plan.commands : execution.applied;
  }
};

// Joins a plan and its run (an empty run for a plan that failed).
Saccade join(Plan plan, Execution execution);
// Runs the plan's commands on the physics from rest at the request's start, through the plant's motor noise (its
// draw request.noise_seed) when it has any.
Execution execute_plan(const PlantModel& model, const PlanRequest& request, const Plan& plan);
// plan, then execute_plan when the plan is ok, joined.
Saccade plan_and_execute(const Planner& planner, const PlantModel& model, const PlanRequest& request);

}  // namespace eyeplant
