// The NARX surrogate as the shooting planner's dynamics (002 S11, 000 eqs. 17-19): a rollout of 3 ms steps from the
// resting history, backpropagation through time for dJ/du (surrogate/rollout.hpp), and its forward sensitivities.
#pragma once

#include "eyeplant/planners/shooting/dynamics.hpp"
#include "eyeplant/plant/plant_model.hpp"
#include "eyeplant/surrogate/narx.hpp"

namespace eyeplant {

class NarxDynamics final : public ShootingDynamics {
 public:
  // The surrogate must belong to this plant (its plant hash): std::invalid_argument otherwise.
  NarxDynamics(const PlantModel& model, const NarxModel& surrogate);
  std::string_view name() const override { return "the surrogate"; }
  std::string identity() const override;
  int step_ms() const override { return net_.step_ms; }
  std::unique_ptr<RolloutData> create_data(int max_steps) const override;
  void forward(RolloutData& data, const Vec3& start, std::span<const Vec6> u, std::span<Vec6> y,
               bool keep) const override;
  void backward(RolloutData& data, std::span<const Vec6> dy, std::span<Vec6> du) const override;
  void sensitivities(RolloutData& data, const Eigen::MatrixXd& phi, int first,
                     std::span<StateSensitivity> sy) const override;
  const NarxModel& surrogate() const { return net_; }

 private:
  const NarxModel& net_;
};

}  // namespace eyeplant
