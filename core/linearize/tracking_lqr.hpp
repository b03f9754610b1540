// Feedback gains along a planned trajectory: the time-varying, finite-horizon LQR of the plant linearized along it
// (the feedback half of iLQR/DDP; Todorov and Li 2005), discrete-time on the plan's 1 ms sample grid, eye only.
// Local tracking error of a state R, w against the planned R_bar, w_bar (000 eqs. 9-16's coordinates, along a moving
// state): dx = [eta, dw], R = R_bar exp(eta^), dw = w_body - w_bar_body. Its dynamics, linearized at the planned
// state and command (002 eq. S1 through rhs_jacobians):
//   eta' = dw - w_bar x eta,   dw' = I^-1 K_eta eta + df_w/dw dw + I^-1 B_u du,
// discretized with the command held over the sample (zero-order hold). The command that tracks the plan is
// u = u_bar - K_k dx_k = u_bar + K_k (planned - measured).
#pragma once

#include <string>
#include <vector>

#include "eyeplant/linearize/linearization.hpp"

namespace eyeplant {

using TrackingError = Vec6;                        // [eta (rad), dw (rad/s)]
using TrackingGain = Eigen::Matrix<double, 6, 6>;  // rad of command per unit of TrackingError

// The costs of the LQR, Bryson's rule: each weight is 1 / (the deviation accepted)^2. Defaults: 0.1 deg of
// orientation (the end-point accuracy a corrective saccade is not worth below: issue 31's threshold is 0.2 deg),
// 10 deg/s of velocity (a tenth of a 10 deg saccade's peak; velocity is the noisier measurement), 0.05 rad of
// command correction per motor (1 % of the pretension's 5 rad; 0.5 mm of cable at the 10 mm spindle). The final
// state is weighted `final_scale` times the running cost.
struct TrackingWeights {
  double orientation = 1.0 / (0.1 / kDegPerRad * 0.1 / kDegPerRad);     // 1 / rad^2
  double velocity = 1.0 / ((10.0 / kDegPerRad) * (10.0 / kDegPerRad));  // 1 / (rad/s)^2
  double command = 1.0 / (0.05 * 0.05);                                 // 1 / rad^2
  double final_scale = 10.0;
};
// Why the weights are meaningless (each finite and within 1e-6..1e12), or empty.
std::string tracking_weights_violation(const TrackingWeights& w);

// A state as the plan and the robot give it: the eye in head (half-radians) and its head-frame angular velocity.
struct TrackedState {
  Vec3 r = Vec3::Zero(), w = Vec3::Zero();
};

// dx of `measured` against `planned`.
TrackingError tracking_error(const TrackedState& planned, const TrackedState& measured);

// The discrete-time local linearization over one sample dt at the planned state and command (eye only).
LinearPlant tracking_step(const PlantModel& model, const TrackedState& planned, const Vec6& u, double dt);

// Finite-horizon discrete LQR by the backward Riccati recursion: x_{k+1} = A_k x_k + B_k u_k, cost
// sum_k (x_k' Q x_k + u_k' R u_k) + x_N' Q_N x_N; returns K_0..K_{N-1} of u_k = -K_k x_k. Q, Q_N symmetric
// positive semidefinite, R positive definite (throws std::invalid_argument otherwise, or when the sizes differ).
std::vector<Eigen::MatrixXd> finite_horizon_lqr(const std::vector<LinearPlant>& steps, const Eigen::MatrixXd& q,
                                                const Eigen::MatrixXd& r, const Eigen::MatrixXd& q_final);

// The gains along a plan: `states` are the N + 1 planned states (before each command and after the last), `commands`
// the N commands. Throws std::invalid_argument with a sentence for a plant with the head, sizes that do not match,
// numbers that are not finite or bad weights; std::runtime_error when a gain comes out not finite.
std::vector<TrackingGain> tracking_gains(const PlantModel& model, const std::vector<TrackedState>& states,
                                         const std::vector<Vec6>& commands, const TrackingWeights& weights = {});

}  // namespace eyeplant
