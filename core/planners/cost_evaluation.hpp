// The cost of one candidate duration along a trajectory, term by term from the table, and its exact gradient
// with respect to the states and the commands; a planner chains the state part through its own model (BPTT on
// the surrogate, the linear model, or the physics) to its decision variables. No allocation.
#pragma once

#include <span>

#include "eyeplant/planners/cost_residuals.hpp"

namespace eyeplant {

// Where the gradient goes: dJ/dx_t for t = 0..K+W and dJ/du_t for t = 0..K, added to what is there.
struct CostGradient {
  std::span<Vec6> dx;
  std::span<Vec6> du;
};

// x: x_0..x_{K+W}; u: u_0..u_K. Terms of zero weight are evaluated (their value is reported) but add no gradient.
Costs evaluate_costs(const CostWeights& w, const CostSetup& setup, std::span<const Vec6> x, std::span<const Vec6> u,
                     CostGradient* gradient = nullptr);

}  // namespace eyeplant
