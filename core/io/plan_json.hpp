// A plan as JSON: the figures of the physics run, the planner's costs and the commands that drove the physics.
#pragma once

#include <nlohmann/json.hpp>

#include "planners/planner.hpp"

namespace eyeplant {

nlohmann::json plan_to_json(const PlanRequest& request, const PlanResult& result, const std::string& planner);

}  // namespace eyeplant
