#include "eyeplant/planners/narx/narx_dynamics.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "eyeplant/plant/plant_config.hpp"
#include "eyeplant/surrogate/rollout.hpp"

namespace eyeplant {

namespace {
struct NarxData final : RolloutData {
  NarxData(int hidden, int max_steps) : rollout(hidden, 1, max_steps), scaled(hidden, kNarxInputs) {}
  NarxRollout rollout;
  Eigen::MatrixXd scaled;  // (1 - h_t^2) w1 / in_scale, one step's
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

// x_{t+1} = x_t + out_scale (w2 tanh(w1 (z_t - in_mean) / in_scale + b1) + b2), z_t = [x_t, x_{t-1}, x_{t-2}, u_t]
// (002 eq. S11): dx_{t+1} = dx_t + J_t dz_t, J_t = out_scale w2 (1 - h_t^2) w1 / in_scale, the resting history's
// sensitivities zero, du_t(c)/dmu(c n + i) = phi(i, t). The cost's state is the surrogate's, sy the tangents: each
// t's are its lags', so every t is filled, whatever `first`.
void NarxDynamics::sensitivities(RolloutData& data, const Eigen::MatrixXd& phi, int,
                                 std::span<StateSensitivity> sy) const {
  NarxData& d = static_cast<NarxData&>(data);
  const Eigen::Index n = phi.rows();
  Eigen::Matrix<double, 6, kNarxInputs> j;
  sy[0].setZero();
  for (int t = 0; t < d.steps; ++t) {
    const auto slope = 1.0 - d.rollout.hidden(t).col(0).array().square();
    d.scaled = ((net_.w1.array().rowwise() / net_.in_scale.transpose().array()).colwise() * slope).matrix();
    j.noalias() = net_.w2 * d.scaled;
    j = net_.out_scale.asDiagonal() * j;
    StateSensitivity& next = sy[static_cast<std::size_t>(t + 1)];
    const StateSensitivity& now = sy[static_cast<std::size_t>(t)];
    next.noalias() = now + j.leftCols<6>() * now;
    for (int lag = 1; lag <= std::min(t, 2); ++lag)
      next.noalias() += j.middleCols<6>(6 * lag) * sy[static_cast<std::size_t>(t - lag)];
    if (t < phi.cols())
      for (int c = 0; c < kCables; ++c) next.middleCols(c * n, n).noalias() += j.col(18 + c) * phi.col(t).transpose();
  }
}

}  // namespace eyeplant
