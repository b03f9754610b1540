// The vocabulary in which the cost terms are written: squared residuals of the planned trajectory, in the
// manner of Crocoddyl's residual models. A candidate duration has the commands u_0..u_K on the planner's grid
// (the rest of the window held at the goal's pretension) and the states x_0..x_{K+W}; a term names its
// residuals, and a sink turns them into what its planner needs: the value and its exact gradient along a
// trajectory (cost_evaluation.hpp), or the quadratic program of the linear route (linear/linear_qp.hpp), which
// is exact because every residual here is affine in the states and the commands.
#pragma once

#include <memory>
#include <optional>
#include <span>

#include "eyeplant/planners/cost_table.hpp"
#include "eyeplant/planners/noise_sensitivity.hpp"

namespace eyeplant {

// A 2D goal's line of sight and how a planner's state holds the orientation: its rotation vector (the surrogate:
// r, half-radians) or a local rotation at a base (the linear route: R = R(base) exp(eta^), eta in rad). `unit`
// converts a gaze angle (rad) to the planner's orientation units, so that the 2D accuracy weighs a miss as the 3D
// one does (a rotation of alpha moves r by ~alpha / 2 and eta by alpha).
struct GazeGoal {
  Vec3 line = Vec3::UnitX();  // the goal's line of sight, head frame
  bool local = false;         // the state's orientation is eta at `base` (else the rotation vector r)
  Quat base = Quat::Identity();
  double unit = 0.5;
  // The line of sight of a state's orientation part, and its Jacobian with respect to that part.
  Vec3 of(const Vec3& orientation, Mat3* jacobian = nullptr) const;
};

struct CostSetup {
  int k = 0;                    // the last planned command is u_K; D = K step_ms
  int window = kDefaultWindow;  // W: the states x_{K+1}..x_{K+W} after D
  double step_ms = 1.0;         // of the planner's grid
  double beta = kDefaultBeta;
  double state_scale = 1.0;     // multiplies every state residual: the planner's units (docs/model.md "Linear planner")
  Vec6 x_goal = Vec6::Zero();   // the goal state in the planner's coordinates
  Vec6 u_start = Vec6::Zero();  // the start's pretension, u_{-1}
  Vec6 u_goal = Vec6::Zero();   // the goal's pretension, held after u_K
  std::shared_ptr<const NoiseSensitivity> noise;  // the motor noise's effect on the window's states; empty: no noise
  std::optional<GazeGoal>
      gaze;  // a 2D goal: the accuracy measures the line of sight (x_goal still names the end's rest)
  double duration_ms() const { return k * step_ms; }
};

class ResidualSink {
 public:
  virtual ~ResidualSink() = default;
  virtual void constant(double value) = 0;            // a term of D alone, added as it is
  virtual void state(int t, const Vec6& target) = 0;  // r = s (x_t - target)
  virtual void state_change(int t) = 0;               // r = s (x_t - x_{t-1})
  // r = s [unit (gaze(x_t) - gaze_G); velocity of x_t]: a 2D goal's state residual (setup.gaze)
  virtual void gaze(int t) = 0;
  virtual void command(int t, const Vec6& target) = 0;  // r = u_t - target, t <= K
  virtual void command_change(int t) = 0;               // r = u_t - u_{t-1}, t <= K, u_{-1} = u_start
  // r = sum_i m_i (u_{j0+i}(c) - ref) + offset: linear in one motor's commands j0.. (all <= K)
  virtual void channel_commands(int c, int j0, std::span<const Vec6> m, double ref, const Vec6& offset) = 0;
};

}  // namespace eyeplant
