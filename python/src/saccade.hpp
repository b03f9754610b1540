// A planned and executed saccade as Python sees it.
#pragma once

#include "convert.hpp"
#include "planners/saccade.hpp"

namespace eyeplant::py {

// The plan's JSON (io/plan_json.hpp: status, duration, metrics, weights, costs, duration sweep) with
// `commands` (N, 6), the commands that drove the run, and `trajectory` (trajectory_to_python) as arrays.
pyb::dict saccade_to_python(const PlanRequest& req, const Saccade& s, const std::string& planner);

}  // namespace eyeplant::py
