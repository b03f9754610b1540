// A Gauss-Newton inner solver for one candidate duration of the shooting planner (issue 33): every term of the cost
// table is a sum of weighted squared residuals (cost_residuals.hpp), so with the dynamics' forward sensitivities
// dy_t/dmu (dynamics.hpp) the residuals' Jacobian J gives the normal equations H = 2 sum w J'J, g = 2 sum w J'r (g the
// exact gradient). Levenberg-Marquardt steps (Marquardt's scaling, H + lambda diag H) under the bounds 0 <= mu <= the
// upper end of basis_solve.hpp: the lower bound by a box QP on the step (qp/box_qp.hpp), the upper by projection of
// the trial point; a step is taken when the cost falls, and the solve stops when it falls by less than ftol_rel of
// itself, as NLopt's ftol_rel does. From a good start (the plan atlas) it converges in a few iterations where L-BFGS
// needs many (docs/model.md "Gauss-Newton").
#pragma once

#include <Eigen/Core>
#include <string>

#include "eyeplant/planners/shooting/shooting_problem.hpp"
#include "eyeplant/plant/plant_params.hpp"
#include "eyeplant/qp/box_qp.hpp"

namespace eyeplant {

// The normal equations of the cost's residuals at one trajectory, in the basis weights mu (6n of them).
struct NormalEquations {
  Eigen::MatrixXd h;                  // 6n x 6n, 2 sum w J'J (symmetric, both triangles)
  Eigen::VectorXd g;                  // 6n, 2 sum w J'r = dJ/dmu
  StateSensitivity j;                 // one residual block's Jacobian (workspace)
  Eigen::VectorXd dphi;               // one command change's basis difference (workspace)
  Eigen::MatrixXd commands;           // n x n: the command residuals' J'J, the same in each motor's block (workspace)
  void resize(Eigen::Index n_basis);  // outside the iterations
};

// The cost table's terms along y and u (u_0..u_K on the basis phi) with their normal equations from sy = dy_t/dmu.
Costs evaluate_normal_equations(const CostWeights& w, const CostSetup& setup, std::span<const Vec6> y,
                                std::span<const Vec6> u, std::span<const StateSensitivity> sy,
                                const Eigen::MatrixXd& phi, NormalEquations& out);

// The problem's costs and normal equations at mu: one rollout with its sensitivities (p.sy).
Costs shooting_normal_equations(ShootingProblem& p, const double* mu, NormalEquations& out);

struct GaussNewtonSolve {
  int max_iterations = 8;  // linearizations
  double ftol_rel = 1e-6;
};

// One candidate's workspace, sized per candidate (resize) so that the iterations do not allocate.
struct GaussNewtonWorkspace {
  NormalEquations ne;
  Eigen::MatrixXd damped;
  Eigen::VectorXd step, lower, trial;
  BoxQp qp;
  Costs costs;  // after a solve: the costs at its mu, whose rollout the problem's y then holds
  void resize(Eigen::Index n_basis);
};

// Optimizes mu in place from its start (clamped into the bounds first); p.evaluations counts the rollouts. Returns why
// the solve failed at D = duration_ms, or empty; after a solve, ws.costs and p.y are mu's (no rollout needed after).
std::string solve_gauss_newton(ShootingProblem& p, const RangeParams& ranges, const GaussNewtonSolve& how,
                               int duration_ms, Eigen::VectorXd& mu, GaussNewtonWorkspace& ws);

}  // namespace eyeplant
