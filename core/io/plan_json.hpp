// A saccade as JSON: the figures of its run, the planner's weights and costs (named by the cost table) and the
// commands that drove the run.
#pragma once

#include <nlohmann/json.hpp>

#include "eyeplant/execution/saccade.hpp"

namespace eyeplant {

// {"duration": .., "accuracy": .., ..., "total": ..}
nlohmann::json costs_to_json(const Costs& c);
// {"duration": 1, "accuracy": 25, ..., "beta_per_ms": .., "window": 5}
nlohmann::json weights_to_json(const CostWeights& w);

nlohmann::json saccade_to_json(const PlanRequest& request, const Saccade& saccade, const std::string& planner);

}  // namespace eyeplant
