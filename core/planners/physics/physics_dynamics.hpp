// The physics itself as the shooting planner's dynamics: the plant's RK4 at its sample time (the command held per
// sample, as `simulate` runs it), and dJ/du by the discrete adjoint of that scheme (and its forward sensitivities for
// Gauss-Newton): the exact transpose of each RK4 step's linearization (its four stages and the quaternions'
// renormalization after the sample), the sample and its linearization being linearize/rk4_linearization.hpp's
// (identification's sensitivities run them forwards). Any plant the configuration allows (wrapping, pulleys, the head).
#pragma once

#include "eyeplant/planners/shooting/dynamics.hpp"
#include "eyeplant/plant/plant_model.hpp"

namespace eyeplant {

class PhysicsDynamics final : public ShootingDynamics {
 public:
  explicit PhysicsDynamics(const PlantModel& model) : model_(model) {}
  std::string_view name() const override { return "the physics"; }
  std::string identity() const override;
  int step_ms() const override;
  std::unique_ptr<RolloutData> create_data(int max_steps) const override;
  void forward(RolloutData& data, const Vec3& start, std::span<const Vec6> u, std::span<Vec6> y,
               bool keep) const override;
  void backward(RolloutData& data, std::span<const Vec6> dy, std::span<Vec6> du) const override;
  void sensitivities(RolloutData& data, const Eigen::MatrixXd& phi, int first,
                     std::span<StateSensitivity> sy) const override;
  // The flat states x_0..x_N of the last forward (for tests).
  static std::span<const StateVec> states(const RolloutData& data);

 private:
  const PlantModel& model_;
};

// The cost's state of a flat state: the eye's rotation vector and head-frame angular velocity relative to the head.
Vec6 physics_cost_state(const StateVec& x);

}  // namespace eyeplant
