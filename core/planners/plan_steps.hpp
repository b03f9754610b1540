// The steps every planner shares around its own optimization: validate the request and solve the
// pretension at its start and goal (000 eq. 28), and execute the plan on the physics.
#pragma once

#include "planners/planner.hpp"
#include "pretension/equilibrium_map.hpp"

namespace eyeplant {

// False (with res.status and res.message set) when the request is invalid or an end cannot be held.
bool prepare_saccade(const PlantModel& model, const PretensionSolver& pretension, const EquilibriumMap* map,
                     const PlanRequest& req, PlanResult& res, Pretension& start, Pretension& goal);

// Runs res.commands on the physics from rest at req.start; compares the planner's own prediction of the
// orientation at sample `predicted_at` with the physics there.
void execute_plan(const PlantModel& model, const PlanRequest& req, const Vec3& predicted, std::size_t predicted_at, PlanResult& res);

}  // namespace eyeplant
