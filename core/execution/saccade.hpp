// A saccade: a plan joined with the run that executed it, on the physics (execute_plan) or on a robot (the
// bridge's robot_run). The plan stays what the planner returned; the run is measured on its own.
#pragma once

#include "eyeplant/execution/execution.hpp"
#include "eyeplant/linearize/tracking_feedback.hpp"
#include "eyeplant/planners/planner.hpp"
#include "eyeplant/planners/planner_set.hpp"

namespace eyeplant {

struct CorrectiveSaccade;

struct Saccade {
  Plan plan;
  Execution execution;
  PlanStatus status = PlanStatus::Ok;  // the plan's, or out_of_range / solver_failed when its run stopped early
  std::string message;
  double prediction_error_deg = 0.0;  // the planner's model against the run at sample plan.predicted_at
  // When the request asked for them: the feedback gains along the run, one per command (linearize/tracking_lqr.hpp),
  // u_k = command_k - K_k dx_k with dx_k the state's error against sample k.
  std::vector<TrackingGain> gains;
  // The corrective saccades that followed it to the same target, in order (a robot's closed loop: `eyeplant execute
  // --corrections N`); a primary saccade's only.
  std::vector<CorrectiveSaccade> corrections;
  bool ok() const { return status == PlanStatus::Ok; }
  // The commands that drove the run: what the robot applied, or the plan's on the physics.
  const std::vector<Vec6>& driving_commands() const {
    return execution.applied.empty() ? plan.commands : execution.applied;
  }
};

// A corrective saccade after a primary one: its request (`start` where the last saccade left the eye, as measured;
// `goal` the corrected aim it was planned to) and the saccade.
struct CorrectiveSaccade {
  PlanRequest request;
  Saccade saccade;
};

// Joins a plan and its run (an empty run for a plan that failed).
Saccade join(Plan plan, Execution execution);
// Runs the plan's commands on the physics from rest at the request's start, through the plant's motor noise (its
// draw request.noise_seed) when it has any.
Execution execute_plan(const PlantModel& model, const PlanRequest& request, const Plan& plan);
// The gains of `model` linearized along the saccade's run of its commands (tracking_lqr.hpp, default weights).
std::vector<TrackingGain> feedback_gains(const PlantModel& model, const Saccade& s);
// The saccade's gains as the points a closed loop plays (linearize/tracking_feedback.hpp): at each command, the state
// of the run's sample before it and its gain. Throws std::invalid_argument when it carries no gain per command.
std::vector<TrackingPoint> tracking_points(const Saccade& s);
// plan, then execute_plan when the plan is ok, joined, with the feedback gains when the request asks for them.
Saccade plan_and_execute(const Planner& planner, const PlantModel& model, const PlanRequest& request);
// The same with the set's planner of that name (it may load or train the surrogate first: PlannerSet::planner).
Saccade plan_and_execute(PlannerSet& set, const std::string& planner_name, const PlanRequest& request);

}  // namespace eyeplant
