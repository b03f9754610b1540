#include "eyeplant/planners/noise_sensitivity.hpp"

#include <algorithm>
#include <cmath>

#include "eyeplant/linearize/linearization.hpp"

namespace eyeplant {

NoisePropagation noise_propagation(const PlantModel& model, const Vec3& goal, const Vec6& u_goal, const Vec6& u_start,
                                   double step_ms, const Mat6& to_units) {
  PlantParams eye_only = model.params();
  eye_only.head.enabled = false;
  const PlantModel eye(eye_only);
  Equilibrium eq;
  eq.eye_in_head = quat_from_rvec(goal);
  eq.u = u_goal;
  const LinearPlant d = discretize(linearize(eye, eq), 1e-3 * step_ms);
  NoisePropagation p;
  p.ad = d.A;
  p.bd = d.B;
  p.to_units = to_units;
  p.noise = model.params().motor_noise;
  p.step_ms = step_ms;
  p.reference = p.noise.scales == NoiseScales::Absolute ? Vec6::Zero() : u_start;
  return p;
}

std::shared_ptr<const NoiseSensitivity> noise_sensitivity(const NoisePropagation& p, int k, int window) {
  auto n = std::make_shared<NoiseSensitivity>();
  n->sigma = p.noise.multiplicative_sd;
  n->additive = p.noise.additive_sd;
  n->hold_steps = std::max(1, static_cast<int>(std::lround(p.noise.hold_ms / p.step_ms)));
  n->reference = p.reference;
  n->k = k;
  n->window = window;
  n->s.resize(static_cast<std::size_t>(window * (k + window)));
  for (int t = k + 1; t <= k + window; ++t) {
    Mat6 power = p.to_units;  // P Ad^(t-1-j), from j = t-1 down
    for (int j = t - 1; j >= 0; --j) {
      n->s[static_cast<std::size_t>((t - k - 1) * (k + window) + j)] = power * p.bd;
      power = power * p.ad;
    }
  }
  return n;
}

Mat6 predicted_covariance(const NoisePropagation& p, std::span<const Vec6> u, int t) {
  const int hold = std::max(1, static_cast<int>(std::lround(p.noise.hold_ms / p.step_ms)));
  std::vector<Mat6> s(static_cast<std::size_t>(t));
  Mat6 power = p.to_units;
  for (int j = t - 1; j >= 0; --j) {
    s[static_cast<std::size_t>(j)] = power * p.bd;
    power = power * p.ad;
  }
  Mat6 cov = Mat6::Zero();
  for (int j0 = 0; j0 < t; j0 += hold)
    for (int c = 0; c < kCables; ++c) {
      Vec6 mult = Vec6::Zero(), add = Vec6::Zero();
      for (int j = j0; j < std::min(j0 + hold, t); ++j) {
        mult += s[static_cast<std::size_t>(j)].col(c) * (u[static_cast<std::size_t>(j)](c) - p.reference(c));
        add += s[static_cast<std::size_t>(j)].col(c);
      }
      cov += p.noise.multiplicative_sd * p.noise.multiplicative_sd * mult * mult.transpose() +
             p.noise.additive_sd * p.noise.additive_sd * add * add.transpose();
    }
  return cov;
}

Mat6 rvec_units_at(const Vec3& goal) {
  // r(eta) = rvec(q_G exp(eta)), by central differences; w = R_G dw (head frame from eye frame)
  const Quat q = quat_from_rvec(goal);
  Mat6 p = Mat6::Zero();
  const double h = 1e-6;
  for (int i = 0; i < 3; ++i)
    p.block<3, 1>(0, i) =
        (rvec_from_quat(q * exp_map(h * Vec3::Unit(i))) - rvec_from_quat(q * exp_map(-h * Vec3::Unit(i)))) / (2.0 * h);
  p.block<3, 3>(3, 3) = q.toRotationMatrix();
  return p;
}

Mat6 start_local_units(const Vec3& start, const Vec3& goal) {
  // eta_S = log(R_S^T R_G exp(eta_G)): d eta_S / d eta_G = J_r^-1(log(R_S^T R_G)); body-frame velocities are the same
  Mat6 p = Mat6::Identity();
  p.block<3, 3>(0, 0) = inverse_right_jacobian(log_map(quat_from_rvec(start).conjugate() * quat_from_rvec(goal)));
  return p;
}

}  // namespace eyeplant
