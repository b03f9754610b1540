// One candidate duration's basis weights optimized by NLopt, as the nonlinear planners (narx, physics) do it: u >= 0
// through mu >= 0, and u within the commands the plant accepts through mu <= its upper end (the basis is positive and
// sums to one, so each u_k lies between its weights' least and largest).
#pragma once

#include <nlopt.h>

#include <Eigen/Core>
#include <string>

#include "eyeplant/plant/plant_params.hpp"

namespace eyeplant {

struct BasisSolve {
  nlopt_algorithm algorithm = NLOPT_LD_LBFGS;
  int max_evaluations = 15;
  double ftol_rel = 1e-6;
};

// Optimizes mu in place from its start (clamped into the bounds first). NLopt's ROUNDOFF_LIMITED and MAXEVAL_REACHED
// keep its best iterate, which is used as it is; the bounds are checked after, not trusted. Returns why the solve
// failed at D = duration_ms, or empty.
std::string solve_basis_weights(nlopt_func objective, void* problem, const RangeParams& ranges, const BasisSolve& how,
                                int duration_ms, Eigen::VectorXd& mu);

}  // namespace eyeplant
