// The QP of one candidate duration on the linear route (000 eq. 23 with 003's terms, eqs. 5.8-5.13),
// condensed onto the Gaussian basis: min 1/2 mu'H mu + g'mu + constant, mu >= 0. It is assembled from the
// cost table's residuals (planners/cost_residuals.hpp), exactly: on the linear model every residual is affine
// in the weights mu.
#pragma once

#include <optional>
#include <vector>

#include "eyeplant/planners/cost_residuals.hpp"
#include "eyeplant/planners/noise_sensitivity.hpp"
#include "eyeplant/plant/plant_model.hpp"

namespace eyeplant {

using Mat6 = Eigen::Matrix<double, 6, 6>;

// The linear route measures its local state (eta in rad, dw in rad/s) in deg and deg/s (the accuracy term of
// the cost table says why).
inline constexpr double kLinearStateScale = kDegPerRad;

// A saccade on the discrete linear model: xi_{t+1} = Ad xi_t + Bd (u_t - u_start), xi_0 = 0 at the start's
// equilibrium; commands on the basis for t = 0..D, then held at u_goal (the goal's pretension).
struct LinearSaccade {
  Mat6 ad, bd;
  Vec6 u_start, u_goal;
  Vec6 xi_goal;                           // [eta_G (rad), 0]: the goal in the start's local coordinates
  std::optional<NoisePropagation> noise;  // the motor noise's, when the plant has any
  std::optional<GazeGoal> gaze;           // a 2D goal's line of sight (the accuracy measures it alone)
};

// The saccade from rest at `start` (held by u_start) to `goal` (held by u_goal) on the eye plant linearized at
// the start (000 VI-A) and discretized with the exact zero-order hold at the sample time; the head is held
// fixed, as the seeds control the eye (003 ch. 5).
LinearSaccade linearized_saccade(const PlantModel& model, const Vec3& start, const Vec3& goal, const Vec6& u_start,
                                 const Vec6& u_goal);

// The cost table's view of a candidate of D ms on this saccade.
CostSetup linear_cost_setup(const LinearSaccade& s, const CostWeights& w, int duration_ms);

struct LinearQp {
  int duration_ms = 0;
  Eigen::MatrixXd phi;  // N x (D + 1) basis
  Eigen::MatrixXd h;    // 6N x 6N, channel-major weights mu(c N + i)
  Eigen::VectorXd g;
  double constant = 0.0;  // so that the objective equals the weighted costs other than the duration's
};

LinearQp assemble_linear_qp(const LinearSaccade& s, const CostWeights& w, int duration_ms);

// u_t(c) = sum_i phi(i, t) mu(c N + i), t = 0..D (000 eq. 26).
std::vector<Vec6> basis_commands(const Eigen::MatrixXd& phi, const Eigen::VectorXd& mu);

// Every cost term by running the linear model over the commands (independent of the assembly);
// xi_end receives the local state at D + W.
Costs evaluate_linear(const LinearSaccade& s, const std::vector<Vec6>& u, const CostWeights& w, int duration_ms,
                      Vec6* xi_end = nullptr);

}  // namespace eyeplant
