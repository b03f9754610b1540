// The plant's RK4 over one sample (integrate/rk4.cpp: rk4_substeps classical steps with the command held, the
// quaternions renormalized after the sample) with its linearization: each stage's point and the rhs Jacobians there
// (rhs_jacobian.hpp), and the renormalization's Jacobian. The physics planner's discrete adjoint runs it backwards
// (planners/physics/), identification's forward sensitivities forwards (identify/trajectory_sensitivity.hpp).
#pragma once

#include <span>

#include "eyeplant/linearize/rhs_jacobian.hpp"

namespace eyeplant {

// One stage of a substep: where f was evaluated, and df/dx, df/du there.
struct Rk4Stage {
  StateVec at;
  RhsJacobianX a;
  RhsJacobianU b;
};

// RK4's stages: stage i is evaluated at x + kRk4Shift[i] h k_{i-1}, and x + h sum_i kRk4Weight[i] k_i is the step.
inline constexpr double kRk4Shift[4] = {0.0, 0.5, 0.5, 1.0};
inline constexpr double kRk4Weight[4] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};

// Advances x over one sample under u (no head torque), as Rk4Integrator does; pre_norm is the state before the
// renormalization. With stages (4 per substep, in order), each stage's point and Jacobians are recorded in them.
void rk4_sample(const PlantModel& model, const Vec6& u, StateVec& x, StateVec& pre_norm, std::span<Rk4Stage> stages,
                PlantData& pd);

// The renormalization N of both quaternions: dN/dx v (forward, on each column of v), and lambda' dN/dx (adjoint),
// each quaternion block through (I - q_hat q_hat') / |q| at the state before it.
template <class M>
void normalization_tangent(const StateVec& pre, M& v) {
  for (int at : {0, 7}) {
    const double norm = pre.template segment<4>(at).norm();
    const Eigen::Vector4d q = pre.template segment<4>(at) / norm;
    auto block = v.template middleRows<4>(at);
    block = (block - q * (q.transpose() * block)) / norm;
  }
}
StateVec normalization_adjoint(const StateVec& pre, StateVec lambda);

}  // namespace eyeplant
