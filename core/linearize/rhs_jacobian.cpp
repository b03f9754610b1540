#include "eyeplant/linearize/rhs_jacobian.hpp"

#include "eyeplant/linearize/linearization.hpp"

namespace eyeplant {

namespace {
void rhs_jacobians_numeric(const PlantModel& model, const StateVec& x, const Vec6& u, RhsJacobianX& a,
                           RhsJacobianU& b) {
  PlantData d;
  StateVec fp, fm, xp, xm;
  const int n = model.state_dim();
  for (int i = 0; i < n; ++i) {
    const double h = 1e-7 * std::max(1.0, std::abs(x(i)));
    xp = x;
    xm = x;
    xp(i) += h;
    xm(i) -= h;
    model.rhs(xp, u, Vec3::Zero(), fp, d);
    model.rhs(xm, u, Vec3::Zero(), fm, d);
    a.col(i) = (fp - fm) / (2.0 * h);
  }
  for (int m = 0; m < kCables; ++m) {
    Vec6 up = u, um = u;
    up(m) += 1e-6;
    um(m) -= 1e-6;
    model.rhs(x, up, Vec3::Zero(), fp, d);
    model.rhs(x, um, Vec3::Zero(), fm, d);
    b.col(m) = (fp - fm) / 2e-6;
  }
}
}  // namespace

Eigen::Matrix<double, 3, 4> local_rotation_of_quaternion(const double* q) {
  // delta eta = 2 vec(conj(q_hat) (x) delta q_hat); the component of delta q along q_hat drops out
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const double w = q[0] / norm;
  const Vec3 v(q[1] / norm, q[2] / norm, q[3] / norm);
  Eigen::Matrix<double, 3, 4> m;
  m.col(0) = -v;
  m.rightCols<3>() = w * Mat3::Identity() - skew(v);
  return (2.0 / norm) * m;
}

void rhs_jacobians(const PlantModel& model, const StateVec& x, const Vec6& u, RhsJacobianX& a, RhsJacobianU& b) {
  a.setZero();
  b.setZero();
  if (model.has_head()) return rhs_jacobians_numeric(model, x, u, a, b);
  const PlantParams& p = model.params();
  const double* q = x.data();
  const Vec3 w = x.segment<3>(4);
  const Mat3 r = Quat(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  Mat3 k_eta;
  Eigen::Matrix<double, 3, 6> b_u;
  cable_jacobians(model, r, u, k_eta, b_u);
  const Eigen::Matrix<double, 3, 3> i_inv = p.inertia.cwiseInverse().asDiagonal();
  // 002 eq. S1: I dw/dt = R' tau(R, u) - D w - w x I w
  a.block<3, 4>(4, 0) = i_inv * k_eta * local_rotation_of_quaternion(q);
  a.block<3, 3>(4, 4) =
      i_inv * (-Mat3(p.damping.asDiagonal()) - skew(w) * p.inertia.asDiagonal() + skew(p.inertia.cwiseProduct(w)));
  b.block<3, 6>(4, 0) = i_inv * b_u;
  // 003 eq. 3.20: dq/dt = 1/2 q (x) (0, w), linear in q and in w
  a.block<4, 4>(0, 0) << 0, -w.x(), -w.y(), -w.z(), w.x(), 0, w.z(), -w.y(), w.y(), -w.z(), 0, w.x(), w.z(), w.y(),
      -w.x(), 0;
  a.block<4, 4>(0, 0) *= 0.5;
  a.block<4, 3>(0, 4) << -q[1], -q[2], -q[3], q[0], -q[3], q[2], q[3], q[0], -q[1], -q[2], q[1], q[0];
  a.block<4, 3>(0, 4) *= 0.5;
}

}  // namespace eyeplant
