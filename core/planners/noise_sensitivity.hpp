// How the motor noise (sim/motor_noise.hpp) moves the states of the accuracy window, for the expected-accuracy
// term of the cost table: with the plant linearized at the goal (the eye is there when the window is measured) and
// discretized at the planner's step, x_t = sum_j S_{t,j} du_j, S_{t,j} = P Ad^(t-1-j) Bd, P the map from the goal's
// local coordinates into the planner's state units. A draw eps of motor c held over a block b of commands moves x_t
// by sum_{j in b} S_{t,j}[:, c] (u_j(c) - ref_c) eps, so the noise adds to E|x_G - x_t|^2
//   sigma^2 sum_b sum_c |sum_{j in b} S_{t,j}[:, c] (u_j(c) - ref_c)|^2  +  additive^2 sum_b sum_c |sum_{j in b}
//   S_{t,j}[:, c]|^2,
// quadratic in the commands: exact for the QP, with an exact gradient for the surrogate's planner.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "eyeplant/plant/plant_model.hpp"

namespace eyeplant {

using Mat6 = Eigen::Matrix<double, 6, 6>;

struct NoiseSensitivity {
  double sigma = 0.0, additive = 0.0;
  int hold_steps = 1;             // planner steps per draw
  Vec6 reference = Vec6::Zero();  // what eps multiplies is u - reference
  int k = 0, window = 0;
  std::vector<Mat6> s;  // S_{t,j} at (t - k - 1) * (k + window) + j, j < t
  const Mat6& at(int t, int j) const { return s[static_cast<std::size_t>((t - k - 1) * (k + window) + j)]; }
};

// The goal's linearization, discretized at the planner's step, and the map into the planner's units: computed once
// per plan, then a NoiseSensitivity per candidate duration.
struct NoisePropagation {
  Mat6 ad, bd, to_units;
  MotorNoiseParams noise;
  double step_ms = 1.0;
  Vec6 reference = Vec6::Zero();
};
// `to_units`: the planner's state (6) from the goal's local state [eta, dw]; `u_start`: the resting command the
// saccade starts from (what a change-from-rest noise draws around).
NoisePropagation noise_propagation(const PlantModel& model, const Vec3& goal, const Vec6& u_goal, const Vec6& u_start,
                                   double step_ms, const Mat6& to_units);
std::shared_ptr<const NoiseSensitivity> noise_sensitivity(const NoisePropagation& p, int k, int window);

// The covariance the noise gives the state x_t of a run of the commands u_0..u_{t-1} (what the expected-accuracy
// term adds up over its window), in the propagation's units.
Mat6 predicted_covariance(const NoisePropagation& p, std::span<const Vec6> u, int t);

// The narx planner's units (r in rad/2, w in rad/s head frame) from the goal's local state.
Mat6 rvec_units_at(const Vec3& goal);
// The linear planner's units (its start's local state) from the goal's local state.
Mat6 start_local_units(const Vec3& start, const Vec3& goal);

}  // namespace eyeplant
