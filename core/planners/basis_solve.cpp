#include "eyeplant/planners/basis_solve.hpp"

#include <vector>

namespace eyeplant {

std::string solve_basis_weights(nlopt_func objective, void* problem, const RangeParams& ranges, const BasisSolve& how,
                                int duration_ms, Eigen::VectorXd& mu) {
  const double upper_bound = ranges.motor_max + ranges.command_margin;
  mu = mu.cwiseMax(0.0).cwiseMin(upper_bound);
  const unsigned n = static_cast<unsigned>(mu.size());
  nlopt_opt opt = nlopt_create(how.algorithm, n);
  nlopt_set_min_objective(opt, objective, problem);
  const std::vector<double> lower(n, 0.0), upper(n, upper_bound);
  nlopt_set_lower_bounds(opt, lower.data());
  nlopt_set_upper_bounds(opt, upper.data());
  nlopt_set_maxeval(opt, how.max_evaluations);
  nlopt_set_ftol_rel(opt, how.ftol_rel);
  nlopt_set_xtol_rel(opt, 1e-8);
  double f = 0.0;
  const nlopt_result status = nlopt_optimize(opt, mu.data(), &f);
  nlopt_destroy(opt);
  const std::string at = " at D = " + std::to_string(duration_ms) + " ms";
  if (status < 0 && status != NLOPT_ROUNDOFF_LIMITED)
    return "NLopt failed" + at + " (" + nlopt_result_to_string(status) + ")";
  if (!mu.allFinite() || mu.minCoeff() < 0.0 || mu.maxCoeff() > upper_bound)
    return "the optimizer left the bounds" + at;
  return {};
}

}  // namespace eyeplant
