// The fixation cost (000 section VIII and its ref. 17): the effort of holding an orientation r, F(r) = |u*(r)|^2,
// the value of 000 eq. 28 at r (the least-norm pretension that holds the eye there), rad^2, and its exact gradient.
// The implicit function theorem on eq. 28's KKT conditions gives, for the optimum's value, the partial derivative of
// the Lagrangian at the solution (the envelope theorem): dF/deta = lambda' dtau/deta + sum mu_m dlower_m/deta, with
// lambda the multipliers of the torque balance and mu those of the active bounds (the tension floor, u >= 0), recovered
// from stationarity, 2 u + B' lambda - sum nu_k (e_ag + e_ant) - sum mu_m e_m = 0. Only the plant's first derivatives
// enter (the stiffness of linearize/cable_jacobians), so the gradient is as exact as they are: analytic for straight
// cables, central differences of the torque for wrapped cables and pulleys.
#pragma once

#include "eyeplant/pretension/pretension.hpp"

namespace eyeplant {

struct Fixation {
  double value = 0.0;  // |u*|^2, rad^2
  Vec3 gradient_eta =
      Vec3::Zero();  // dF/deta, R = R(r) exp(eta^) (eye frame): eta_x is the torsion about the line of sight
  Vec3 gradient_rvec = Vec3::Zero();  // dF/dr, r the rotation vector (half-radians)
  int active_pairs = 0;               // antagonist pair sums at their bound 2 theta
  int active_floors = 0;              // cables at the tension floor
  int active_zeros = 0;               // motors at u = 0
};

// At a pretension solution p (PretensionSolver::solve at p.rvec).
Fixation fixation_cost(const PretensionSolver& solver, const Pretension& p);

}  // namespace eyeplant
