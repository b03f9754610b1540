// The steps every planner shares before its own optimization: validate the request, resolve its weights
// against the planner's defaults, and solve the pretension at its start and goal (000 eq. 28).
#pragma once

#include "eyeplant/planners/planner.hpp"
#include "eyeplant/pretension/equilibrium_map.hpp"

namespace eyeplant {

// False (with plan.status and plan.message set) when the request is invalid or an end cannot be held;
// otherwise plan.weights, plan.rest_start and plan.rest_goal are set.
bool prepare_saccade(const PlantModel& model, const PretensionSolver& pretension, const EquilibriumMap* map,
                     PlannerKind kind, const PlanRequest& req, Plan& plan);

}  // namespace eyeplant
