// The objective of one candidate duration on the surrogate (002 eqs. S6-S9 with 003 eq. 5.13) and its
// exact gradient with respect to the basis weights, by backpropagation through time.
#pragma once

#include "planners/costs.hpp"
#include "surrogate/rollout.hpp"

namespace eyeplant {

// One candidate duration of K surrogate steps: commands u_k = sum_i mu_i phi_i(k), k = 0..K, then the
// goal's pretension; the surrogate runs from the resting history for K + W steps (002 eqs. S6-S9).
struct NarxSaccadeProblem {
  const NarxModel* net = nullptr;
  const CostWeights* w = nullptr;
  NarxRollout* rollout = nullptr;
  Eigen::MatrixXd phi;  // N x (K + 1)
  int k_steps = 0;
  Vec6 x_start, x_goal, u_start, u_goal;
  bool finite_differences = false;
  int evaluations = 0;
  Eigen::VectorXd grad_u;  // scratch: dJ/du_k at 6 k + c, size 6 (K + 1)
};

// The command of step k at the weights mu (000 eq. 26).
Vec6 narx_command(const NarxSaccadeProblem& p, const double* mu, int k);
// Costs at the weights mu; with grad (6 N entries), also dJ/dmu (exact, or forward differences when
// p.finite_differences). Uses p.rollout as workspace.
Costs narx_saccade_costs(NarxSaccadeProblem& p, const double* mu, double* grad);
double narx_saccade_objective(unsigned n, const double* mu, double* grad, void* problem);  // NLopt signature

}  // namespace eyeplant
