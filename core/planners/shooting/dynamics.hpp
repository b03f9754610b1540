// What the shooting planner needs of a dynamics, as Crocoddyl's solvers need of an action model: its command grid, a
// rollout of the cost's state y_t = [r (rad/2), w (rad/s)] under commands held one step each, and the backward pass
// that turns the cost's dJ/dy_t into dJ/du_t, or the forward pass of the sensitivities dy_t/dmu along the commands'
// basis weights (for the Gauss-Newton solver, shooting/gauss_newton.hpp). The dynamics is an immutable model shared by
// every thread; what one rollout keeps for its backward pass lives in a RolloutData made by create_data(), one per
// thread or session. Implementations: the NARX surrogate with BPTT (planners/narx/narx_dynamics.hpp) and the physics
// with RK4's discrete adjoint (planners/physics/physics_dynamics.hpp); an identified plant is the physics of another
// PlantModel.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "eyeplant/common/types.hpp"

namespace eyeplant {

// dy_t/dmu: 6 x 6n, the columns in the basis weights' order mu(c n + i) (planners/basis.hpp).
using StateSensitivity = Eigen::Matrix<double, 6, Eigen::Dynamic>;

// The workspace of one rollout and its backward pass.
class RolloutData {
 public:
  virtual ~RolloutData() = default;
};

class ShootingDynamics {
 public:
  virtual ~ShootingDynamics() = default;
  // What the rollout runs on, for messages ("the surrogate", "the physics").
  virtual std::string_view name() const = 0;
  // What its rollouts depend on, for the keys of what is cached of its plans (the plant's hash, the surrogate's).
  virtual std::string identity() const = 0;
  // One command is held over each step of this many ms.
  virtual int step_ms() const = 0;
  // A workspace for rollouts of at most max_steps steps; forward and backward do not allocate within it (a longer
  // rollout than any before may grow it once).
  virtual std::unique_ptr<RolloutData> create_data(int max_steps) const = 0;
  // y_0..y_N, N = u.size(): from rest at `start` (r_on, half-radians), u_t held over step t. With `keep`, records
  // what backward needs.
  virtual void forward(RolloutData& data, const Vec3& start, std::span<const Vec6> u, std::span<Vec6> y,
                       bool keep) const = 0;
  // After a forward with keep: given dJ/dy_t for t = 0..N (y_0 is fixed), adds dJ/du_t to du[t] for t < du.size().
  virtual void backward(RolloutData& data, std::span<const Vec6> dy, std::span<Vec6> du) const = 0;
  // After a forward with keep whose commands are u_t(c) = sum_i mu(c n + i) phi(i, t) for t < phi.cols() (n =
  // phi.rows(), 000 eq. 26; the later commands fixed): the sensitivities dy_t/dmu for t = first..N into sy (each
  // 6 x 6n; sy[0] = 0, the start is fixed; sy[t] for t < first may hold anything: the cost reads only the states of
  // its window). No allocation for a basis of a duration within create_data's max_steps.
  virtual void sensitivities(RolloutData& data, const Eigen::MatrixXd& phi, int first,
                             std::span<StateSensitivity> sy) const = 0;
};

}  // namespace eyeplant
