// The linearized plant around an equilibrium (000 eqs. 9-16, 003 ch. 4 and appendix 8).
// Local state in Lie-group coordinates: R = R_bar exp(eta^) for the eye in the head (and the head in
// the world), angular velocities as deviations from zero. Eye only: xi = [eta_e, dw_e] (6), inputs du (6).
// Eye and head: xi = [eta_e, eta_h, dw_e, dw_h] (12), inputs [du (6), dtau_head (3)].
#pragma once

#include <Eigen/Core>

#include "eyeplant/plant/plant_model.hpp"

namespace eyeplant {

// An equilibrium: the eye at rest at q_he under u (elastic torque zero), the head at rest at q_wh held by
// the head torque K_neck log(R_wh) (003 eq. 3.13).
struct Equilibrium {
  Quat eye_in_head = Quat::Identity();
  Quat head_in_world = Quat::Identity();
  Vec6 u = Vec6::Zero();
  Vec3 head_torque(const PlantModel& model) const;
};

struct LinearPlant {
  Eigen::MatrixXd A, B;  // continuous time: d xi / dt = A xi + B dv
};

// d tau_body / d eta (k_eta) and d tau_body / d u (b_u) of the cables' elastic torque in the eye frame at the eye
// orientation R_bar and motor angles u, R = R_bar exp(eta^): analytic for straight cables, by central differences of
// the plant's torque for wrapped cables and pulleys.
void cable_jacobians(const PlantModel& model, const Mat3& r_bar, const Vec6& u, Mat3& k_eta,
                     Eigen::Matrix<double, 3, 6>& b_u);

// Analytic Jacobians at the equilibrium (eye only, or eye and head when the model has the head).
LinearPlant linearize(const PlantModel& model, const Equilibrium& eq);

// The nonlinear plant in the same local coordinates: d xi / dt at local state xi and input deviation dv,
// with d eta / dt = J_r^-1(eta) w_rel (the exact kinematics of R = R_bar exp(eta^)).
Eigen::VectorXd local_dynamics(const PlantModel& model, const Equilibrium& eq, const Eigen::VectorXd& xi,
                               const Eigen::VectorXd& dv);

// Exact zero-order-hold discretization over dt: [Ad Bd; 0 I] = exp([A B; 0 0] dt).
LinearPlant discretize(const LinearPlant& c, double dt);

// Inverse right Jacobian of SO(3): log(R exp(eta^)) = log(R) + J_r^-1(log R) eta + O(|eta|^2).
Mat3 inverse_right_jacobian(const Vec3& phi);
Quat exp_map(const Vec3& eta);

}  // namespace eyeplant
