#include "eyeplant/planners/plan_steps.hpp"

namespace eyeplant {

bool prepare_saccade(const PlantModel& model, const PretensionSolver& pretension, const EquilibriumMap* map,
                     PlannerKind kind, const PlanRequest& req, Plan& plan) {
  if (std::string why = validate_request(model, req); !why.empty()) {
    plan.status = PlanStatus::InvalidRequest;
    plan.message = why;
    return false;
  }
  plan.weights = req.weights.applied_to(default_weights(kind, model.params().motor_noise.on(), req.goal_kind));
  try {
    plan.rest_start = (map ? map->solve(pretension, req.start) : pretension.solve(req.start)).u;
    plan.rest_goal = (map ? map->solve(pretension, req.goal) : pretension.solve(req.goal)).u;
  } catch (const PretensionError& e) {
    plan.status = PlanStatus::Unreachable;
    plan.message = e.what();
    return false;
  }
  plan.goal = req.goal;
  return true;
}

}  // namespace eyeplant
