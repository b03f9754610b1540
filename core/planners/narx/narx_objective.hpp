// The objective of one candidate duration on the surrogate (002 eqs. S6-S9 with 003 eq. 5.13): the cost
// table's terms along the surrogate's rollout, and their exact gradient with respect to the basis weights:
// the table's dJ/dx_t backpropagated through time (BPTT), plus its dJ/du_t, onto the basis.
#pragma once

#include <vector>

#include "planners/cost_residuals.hpp"
#include "surrogate/rollout.hpp"

namespace eyeplant {

// One candidate duration of K surrogate steps: commands u_k = sum_i mu_i phi_i(k), k = 0..K, then the
// goal's pretension; the surrogate runs from the resting history for K + W steps (002 eqs. S6-S9).
struct NarxSaccadeProblem {
  const NarxModel* net = nullptr;
  const CostWeights* w = nullptr;
  NarxRollout* rollout = nullptr;
  Eigen::MatrixXd phi;  // N x (K + 1)
  CostSetup setup;      // k = K, the goal, the pretensions (set by set_duration)
  Vec6 x_start = Vec6::Zero();
  bool finite_differences = false;
  int evaluations = 0;
  // workspace, sized by set_duration: x_0..x_{K+W}, u_0..u_K and the cost's gradient with respect to them
  std::vector<Vec6> x, u, dx, du;

  // Sizes the basis and the workspace for K steps (outside the optimizer's iterations).
  void set_duration(int k_steps, int basis_functions);
};

// The command of step k at the weights mu (000 eq. 26).
Vec6 narx_command(const NarxSaccadeProblem& p, const double* mu, int k);
// Costs at the weights mu; with grad (6 N entries), also dJ/dmu (exact, or forward differences when
// p.finite_differences). Uses p.rollout as workspace.
Costs narx_saccade_costs(NarxSaccadeProblem& p, const double* mu, double* grad);
double narx_saccade_objective(unsigned n, const double* mu, double* grad, void* problem);  // NLopt signature

}  // namespace eyeplant
