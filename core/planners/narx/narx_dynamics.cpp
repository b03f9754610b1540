#include "planners/narx/narx_dynamics.hpp"

#include <stdexcept>
#include <string>

#include "plant/plant_config.hpp"
#include "surrogate/rollout.hpp"

namespace eyeplant {

namespace {
struct NarxData final : RolloutData {
  NarxData(int hidden, int max_steps) : rollout(hidden, 1, max_steps) {}
  NarxRollout rollout;
  int steps = 0;
};
}  // namespace

NarxDynamics::NarxDynamics(const PlantModel& model, const NarxModel& surrogate) : net_(surrogate) {
  if (surrogate.plant_hash != plant_hash(model.params()))
    throw std::invalid_argument("the surrogate was trained on another plant (hash " + surrogate.plant_hash +
                                ", this plant's is " + plant_hash(model.params()) + ")");
}

std::string NarxDynamics::identity() const {
  return "surrogate " + surrogate_hash(net_) + " of plant " + net_.plant_hash;
}

std::unique_ptr<RolloutData> NarxDynamics::create_data(int max_steps) const {
  return std::make_unique<NarxData>(net_.hidden, max_steps);
}

void NarxDynamics::forward(RolloutData& data, const Vec3& start, std::span<const Vec6> u, std::span<Vec6> y,
                           bool) const {
  NarxData& d = static_cast<NarxData&>(data);
  const int steps = static_cast<int>(u.size());
  if (steps > d.rollout.max_steps()) throw std::logic_error("a surrogate rollout longer than its workspace");
  const Vec6 x0 = stacked(start, Vec3::Zero());
  for (int lag = 0; lag < kNarxLags; ++lag) d.rollout.history(lag).col(0) = x0;  // the resting history repeated
  for (int t = 0; t < steps; ++t) d.rollout.command(t).col(0) = u[t];
  d.rollout.forward(net_, steps);
  for (int t = 0; t <= steps; ++t) y[t] = d.rollout.state(t).col(0);
  d.steps = steps;
}

void NarxDynamics::backward(RolloutData& data, std::span<const Vec6> dy, std::span<Vec6> du) const {
  NarxData& d = static_cast<NarxData&>(data);
  d.rollout.zero_state_gradients(d.steps);
  for (int t = 1; t <= d.steps; ++t) d.rollout.state_gradient(t).col(0) = dy[t];
  d.rollout.backward(net_, d.steps, nullptr);
  for (std::size_t t = 0; t < du.size(); ++t) du[t] += d.rollout.command_gradient(static_cast<int>(t)).col(0);
}

}  // namespace eyeplant
