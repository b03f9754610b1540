// The objective of one candidate duration on the physics itself: the cost table's terms along the plant's own RK4
// rollout at 1 ms (the command held per sample, as `simulate` runs it), and their gradient with respect to the basis
// weights by the discrete adjoint of that scheme: the exact transpose of each RK4 step's linearization (its four
// stages and the quaternion's renormalization after the sample), with the rhs Jacobians of linearize/rhs_jacobian.hpp.
#pragma once

#include <vector>

#include "linearize/rhs_jacobian.hpp"
#include "planners/cost_residuals.hpp"

namespace eyeplant {

// One candidate of K steps of 1 ms: u_k = sum_i mu_i phi_i(k), k = 0..K, then the goal's pretension; the plant runs
// from rest at the start for K + W steps. The cost table sees the state as the surrogate's: [r (rad/2), w (head
// frame, rad/s)].
struct PhysicsSaccadeProblem {
  const PlantModel* model = nullptr;
  const CostWeights* w = nullptr;
  Eigen::MatrixXd phi;  // N x (K + 1)
  CostSetup setup;
  StateVec x_start = StateVec::Zero();
  int evaluations = 0;
  // workspace, sized by set_duration: the flat states x_0..x_{K+W}, each substep's stage states and Jacobians, the
  // cost's view y_t and its gradients
  struct Stage {
    RhsJacobianX a;
    RhsJacobianU b;
  };
  std::vector<StateVec> x, pre_norm;  // x_{t+1} = N(pre_norm_t), the state after the substeps before renormalizing
  std::vector<Stage> stages;          // 4 per substep, K + W samples
  std::vector<Vec6> y, u, dy, du;

  void set_duration(int k_steps, int basis_functions);
};

// The cost's state of a flat state: the eye's rotation vector and head-frame angular velocity relative to the head.
Vec6 physics_cost_state(const StateVec& x);

// Costs at the weights mu; with grad (6 N entries), also dJ/dmu by the discrete adjoint.
Costs physics_saccade_costs(PhysicsSaccadeProblem& p, const double* mu, double* grad);
double physics_saccade_objective(unsigned n, const double* mu, double* grad, void* problem);  // NLopt signature

}  // namespace eyeplant
