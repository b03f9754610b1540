// The objective of one candidate duration of the shooting planner (000 eqs. 24-27, 002 eqs. S6-S10): commands on the
// normalized Gaussian basis, u_k = sum_i mu_i phi_i(k) for k = 0..K, then the goal's pretension; the dynamics rolls
// out K + W steps from rest; the cost table's terms along the rollout, and their exact gradient with respect to the
// basis weights: the table's dJ/dy_t through the dynamics' backward pass, plus its dJ/du_t, onto the basis.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "eyeplant/planners/cost_residuals.hpp"
#include "eyeplant/planners/shooting/dynamics.hpp"

namespace eyeplant {

struct ShootingProblem {
  const ShootingDynamics* dynamics = nullptr;
  RolloutData* data = nullptr;
  const CostWeights* w = nullptr;
  Eigen::MatrixXd phi;        // N x (K + 1)
  CostSetup setup;            // k = K and the grid set by set_duration; the goal and the pretensions by the caller
  Vec3 start = Vec3::Zero();  // r_on, at rest
  bool finite_differences = false;  // forward-difference gradients, as the seeds' fmincon did (benchmark only)
  int evaluations = 0;
  // sized by set_duration: u_0..u_{K+W-1} as the dynamics holds them (after K the goal's pretension), y_0..y_{K+W},
  // and the cost's gradient with respect to y and to u_0..u_K
  std::vector<Vec6> u, y, dy, du;
  std::vector<StateSensitivity> sy;  // dy_t/dmu, t = 0..K+W, for Gauss-Newton (gauss_newton.hpp)

  // Sizes the basis and the buffers for K steps (outside the optimizer's iterations).
  void set_duration(int k_steps, int basis_functions);
  // u at the weights mu: the basis' commands for t <= K, then the goal's pretension.
  void set_commands(const double* mu);
};

// The command of step k at the weights mu on the basis phi (000 eq. 26).
Vec6 basis_command(const Eigen::MatrixXd& phi, const double* mu, int k);
// Costs at the weights mu from one rollout, kept for the dynamics' backward pass or sensitivities when `keep`.
Costs rollout_costs(ShootingProblem& p, const double* mu, bool keep);
// Costs at the weights mu; with grad (6 N entries), also dJ/dmu (exact, or forward differences when
// p.finite_differences).
Costs shooting_costs(ShootingProblem& p, const double* mu, double* grad);
double shooting_objective(unsigned n, const double* mu, double* grad, void* problem);  // NLopt's signature

}  // namespace eyeplant
