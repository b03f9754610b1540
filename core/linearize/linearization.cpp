#include "eyeplant/linearize/linearization.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "eyeplant/common/rotation.hpp"

namespace eyeplant {

Quat exp_map(const Vec3& eta) {
  const double a = eta.norm();
  if (a < 1e-12) return Quat(1.0, 0.5 * eta.x(), 0.5 * eta.y(), 0.5 * eta.z()).normalized();
  return Quat(Eigen::AngleAxisd(a, eta / a));
}

Mat3 inverse_right_jacobian(const Vec3& phi) {
  const double t = phi.norm();
  const Mat3 s = skew(phi);
  if (t < 1e-6) return Mat3::Identity() + 0.5 * s + (1.0 / 12.0) * s * s;
  return Mat3::Identity() + 0.5 * s + (1.0 / (t * t) - (1.0 + std::cos(t)) / (2.0 * t * std::sin(t))) * s * s;
}

Vec3 Equilibrium::head_torque(const PlantModel& model) const {
  return model.params().head.neck_stiffness.cwiseProduct(log_map(head_in_world));
}

namespace {
// Wrapped cables (plant/cable_path.hpp) and pulleys (plant/pulley.hpp): central differences of the plant's own
// torque, R = R_bar exp(eta^).
void cable_jacobians_numeric(const PlantModel& model, const Mat3& r_bar, const Vec6& u, Mat3& k_eta,
                             Eigen::Matrix<double, 3, 6>& b_u) {
  PlantData d;
  auto torque = [&](const Mat3& r, const Vec6& uu) {
    model.eval_cables(r, uu, d);
    return Vec3(r.transpose() * d.elastic_torque);
  };
  const double h = 1e-7;
  for (int i = 0; i < 3; ++i) {
    const Mat3 plus = Eigen::AngleAxisd(h, Vec3::Unit(i)).toRotationMatrix(), minus = plus.transpose();
    k_eta.col(i) = (torque(r_bar * plus, u) - torque(r_bar * minus, u)) / (2.0 * h);
  }
  for (int m = 0; m < kCables; ++m) {
    Vec6 up = u, um = u;
    up(m) += 1e-6;
    um(m) -= 1e-6;
    b_u.col(m) = (torque(r_bar, up) - torque(r_bar, um)) / 2e-6;
  }
}
}  // namespace

// tau = sum_m Q_m x f_m with f_m = T_m(L_m) phi_m, d_m = R^T P_m - Q_m, and R^T P = (I - eta^) R_bar^T P:
// dtau/deta = sum_m Q^ (df/dd) p^ with df/dd = a phi phi' + b I (a = k/L0 - T/|d|, b = T/|d|), and by
// Q^ phi = Q x phi, phi' p^ = (phi x p)', Q^ p^ = p Q' - (Q.p) I, each cable's term in closed form.
void cable_jacobians(const PlantModel& model, const Mat3& r_bar, const Vec6& u, Mat3& k_eta,
                     Eigen::Matrix<double, 3, 6>& b_u) {
  const PlantParams& p = model.params();
  if (p.cable_wrapping || p.pulleys.enabled) return cable_jacobians_numeric(model, r_bar, u, k_eta, b_u);
  k_eta.setZero();
  b_u.setZero();
  for (int m = 0; m < kCables; ++m) {
    const CableParams& c = p.cables[m];
    const Vec3 p_body = r_bar.transpose() * c.head_insertion;
    const Vec3 d = p_body - c.eye_insertion;
    const double len = d.norm();
    const Vec3 phi = d / len;
    const double kl = p.cable_stiffness / c.rest_length;
    const double t = kl * (len + p.spindle_radius * u(m) - c.rest_length);
    if (t <= 0.0) continue;  // a slack cable contributes nothing (and is not differentiable at zero)
    const double b = t / len, a = kl - b;
    const Vec3& q = c.eye_insertion;
    k_eta.noalias() += (a * q.cross(phi)) * phi.cross(p_body).transpose() + b * p_body * q.transpose();
    k_eta.diagonal().array() -= b * q.dot(p_body);
    b_u.col(m) = c.eye_insertion.cross(phi) * (kl * p.spindle_radius);
  }
}

LinearPlant linearize(const PlantModel& model, const Equilibrium& eq) {
  const PlantParams& p = model.params();
  const Mat3 r_he = eq.eye_in_head.toRotationMatrix();
  Mat3 k_eta;
  Eigen::Matrix<double, 3, 6> b_u;
  cable_jacobians(model, r_he, eq.u, k_eta, b_u);
  const Mat3 i_inv = p.inertia.cwiseInverse().asDiagonal();
  const Mat3 d_eye = p.damping.asDiagonal();
  LinearPlant lp;
  if (!model.has_head()) {
    // 000 eq. 15 at w_bar = 0: eta' = dw, I dw' = K_eta eta - D dw + B_u du
    lp.A = Eigen::MatrixXd::Zero(6, 6);
    lp.B = Eigen::MatrixXd::Zero(6, 6);
    lp.A.block<3, 3>(0, 3) = Mat3::Identity();
    lp.A.block<3, 3>(3, 0) = i_inv * k_eta;
    lp.A.block<3, 3>(3, 3) = -i_inv * d_eye;
    lp.B.block<3, 6>(3, 0) = i_inv * b_u;
    return lp;
  }
  // 003 eqs. 3.11-3.23 linearized at rest: the eye damping acts on w_rel = dw_e - R_he^T dw_h, the
  // eye's torque reacts on the head (-R_he tau_e), the neck spring acts through J_r^-1(log R_wh).
  const Mat3 ih_inv = p.head.inertia.cwiseInverse().asDiagonal();
  const Mat3 d_neck = p.head.neck_damping.asDiagonal();
  const Mat3 k_neck = p.head.neck_stiffness.asDiagonal();
  const Mat3 jr_inv = inverse_right_jacobian(log_map(eq.head_in_world));
  lp.A = Eigen::MatrixXd::Zero(12, 12);
  lp.B = Eigen::MatrixXd::Zero(12, 9);
  // kinematics
  lp.A.block<3, 3>(0, 6) = Mat3::Identity();
  lp.A.block<3, 3>(0, 9) = -r_he.transpose();
  lp.A.block<3, 3>(3, 9) = Mat3::Identity();
  // eye: I_e dw_e' = K_eta eta_e - D (dw_e - R^T dw_h) + B_u du
  lp.A.block<3, 3>(6, 0) = i_inv * k_eta;
  lp.A.block<3, 3>(6, 6) = -i_inv * d_eye;
  lp.A.block<3, 3>(6, 9) = i_inv * d_eye * r_he.transpose();
  lp.B.block<3, 6>(6, 0) = i_inv * b_u;
  // head: I_h dw_h' = -R (K_eta eta_e - D (dw_e - R^T dw_h) + B_u du) - D_h dw_h - K_h J_r^-1 eta_h + dtau
  lp.A.block<3, 3>(9, 0) = -ih_inv * r_he * k_eta;
  lp.A.block<3, 3>(9, 3) = -ih_inv * k_neck * jr_inv;
  lp.A.block<3, 3>(9, 6) = ih_inv * r_he * d_eye;
  lp.A.block<3, 3>(9, 9) = -ih_inv * (r_he * d_eye * r_he.transpose() + d_neck);
  lp.B.block<3, 6>(9, 0) = -ih_inv * r_he * b_u;
  lp.B.block<3, 3>(9, 6) = ih_inv;
  return lp;
}

Eigen::VectorXd local_dynamics(const PlantModel& model, const Equilibrium& eq, const Eigen::VectorXd& xi,
                               const Eigen::VectorXd& dv) {
  const bool head = model.has_head();
  PlantState s;
  const Vec3 eta_e = xi.segment<3>(0);
  s.eye_in_head = eq.eye_in_head * exp_map(eta_e);
  Vec3 eta_h = Vec3::Zero(), tau = Vec3::Zero();
  if (head) {
    eta_h = xi.segment<3>(3);
    s.head_in_world = eq.head_in_world * exp_map(eta_h);
    s.eye_omega_body = xi.segment<3>(6);
    s.head_omega_body = xi.segment<3>(9);
    tau = eq.head_torque(model) + dv.segment<3>(6);
  } else {
    s.eye_omega_body = xi.segment<3>(3);
  }
  const Vec6 u = eq.u + dv.head<6>();
  StateVec xdot;
  PlantData d;
  model.rhs(s.to_vector(), u, tau, xdot, d);
  const Mat3 r_he = s.eye_in_head.toRotationMatrix();
  const Vec3 w_rel = s.eye_omega_body - r_he.transpose() * s.head_omega_body;
  Eigen::VectorXd out(xi.size());
  if (!head) {
    out = stacked(inverse_right_jacobian(eta_e) * w_rel, xdot.segment<3>(4));
  } else {
    out.head<6>() = stacked(inverse_right_jacobian(eta_e) * w_rel, inverse_right_jacobian(eta_h) * s.head_omega_body);
    out.tail<6>() = stacked(xdot.segment<3>(4), xdot.segment<3>(11));
  }
  return out;
}

LinearPlant discretize(const LinearPlant& c, double dt) {
  const Eigen::Index n = c.A.rows(), m = c.B.cols();
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(n + m, n + m);
  aug.topLeftCorner(n, n) = c.A * dt;
  aug.topRightCorner(n, m) = c.B * dt;
  const Eigen::MatrixXd e = aug.exp();
  return {e.topLeftCorner(n, n), e.topRightCorner(n, m)};
}

}  // namespace eyeplant
