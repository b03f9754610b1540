// The Jacobians of the plant's right-hand side f(x, u) (002 eq. S1, 003 eqs. 3.20-3.23) at any state, for the
// discrete adjoint of the physics planner (planners/physics/). x is the integrators' flat state (plant_state.hpp).
// Eye only: analytic, with the cables' d tau / d eta and d tau / d u of cable_jacobians (analytic for straight
// cables; central differences of the torque for wrapped cables and pulleys); with the head: central differences of
// the whole rhs. A slack cable contributes nothing to either (the kink's one-sided derivative on the slack side).
#pragma once

#include "eyeplant/plant/plant_model.hpp"

namespace eyeplant {

using RhsJacobianX = Eigen::Matrix<double, kStateDim, kStateDim>;
using RhsJacobianU = Eigen::Matrix<double, kStateDim, kCables>;

// df/dx (top-left state_dim x state_dim of a) and df/du (top state_dim rows of b) at x, u (no head torque).
void rhs_jacobians(const PlantModel& model, const StateVec& x, const Vec6& u, RhsJacobianX& a, RhsJacobianU& b);

// d eta / d q of R(q / |q|) = R(q_hat) exp(eta^), a 3 x 4 map of the raw quaternion (w, x, y, z).
Eigen::Matrix<double, 3, 4> local_rotation_of_quaternion(const double* q);

}  // namespace eyeplant
