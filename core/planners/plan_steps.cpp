#include "planners/plan_steps.hpp"

#include "integrate/integrator.hpp"

namespace eyeplant {

bool prepare_saccade(const PlantModel& model, const PretensionSolver& pretension, const EquilibriumMap* map,
                     const PlanRequest& req, PlanResult& res, Pretension& start, Pretension& goal) {
  if (std::string why = validate_request(model, req); !why.empty()) {
    res.status = PlanStatus::InvalidRequest;
    res.message = why;
    return false;
  }
  try {
    start = map ? map->solve(pretension, req.start) : pretension.solve(req.start);
    goal = map ? map->solve(pretension, req.goal) : pretension.solve(req.goal);
  } catch (const PretensionError& e) {
    res.status = PlanStatus::Unreachable;
    res.message = e.what();
    return false;
  }
  res.rest_start = start.u;
  res.rest_goal = goal.u;
  return true;
}

void execute_plan(const PlantModel& model, const PlanRequest& req, const Vec3& predicted, std::size_t predicted_at, PlanResult& res) {
  auto integrator = make_integrator(model);
  res.execution = execute(*integrator, req.start, req.goal, res.commands);
  if (predicted_at < res.execution.trajectory.samples.size())
    res.prediction_error_deg = rotation_between_deg(predicted, res.execution.trajectory.samples[predicted_at].r);
  if (!res.execution.trajectory.ok()) {
    res.status = PlanStatus::SolverFailed;
    res.message = "the physics run of the plan stopped: " + res.execution.trajectory.message;
  }
}

}  // namespace eyeplant
