// The NARX surrogate of the plant (002 eq. S11, 000 eqs. 17-19): with a step of 3 ms,
//   x_{k+1} = x_k + s_out (W2 tanh(W1 z_k + b1) + b2),  z_k = ([x_k, x_{k-1}, x_{k-2}, u_k] - m_in) / s_in,
// x = [r (half-rad), w (rad/s)], u the motor angles held over the step. 24 inputs, 55 tanh ("tansig")
// hidden units, 6 linear outputs: 24 x 55 + 55 + 55 x 6 + 6 = 1711 weights, as 002 counts them. The
// output is written as a correction of x_k (a residual form of the same network): it keeps the free-run
// prediction anchored where a direct output would have to re-learn x_k.
#pragma once

#include <Eigen/Core>
#include <string>

#include "eyeplant/common/types.hpp"

namespace eyeplant {

inline constexpr int kNarxLags = 3;
inline constexpr int kNarxInputs = 6 * kNarxLags + kCables;  // 24
inline constexpr int kNarxMaxHidden = 256;

// tanh(a) = 1 - 2 / (1 + exp(2a)): the same function to round-off, but Eigen vectorizes exp for doubles
// and not tanh (2.7x faster over a hidden layer here), and the planner's rollouts are mostly this.
template <class Array>
auto fast_tanh(const Array& a) {
  return 1.0 - 2.0 / (1.0 + (2.0 * a).exp());
}

struct NarxTrainingReport;

// Immutable once trained: shared by every thread.
struct NarxModel {
  int step_ms = 3;
  int hidden = 55;
  std::string plant_hash;  // the canonical plant configuration it was trained on
  Eigen::MatrixXd w1;      // hidden x 24
  Eigen::VectorXd b1;      // hidden
  Eigen::MatrixXd w2;      // 6 x hidden
  Vec6 b2 = Vec6::Zero();
  Eigen::Matrix<double, kNarxInputs, 1> in_mean, in_scale;
  Vec6 out_scale = Vec6::Ones();    // per-component scale of x_{k+1} - x_k
  Vec6 state_scale = Vec6::Ones();  // per-component spread of x (the free-run loss's units)

  int weight_count() const { return static_cast<int>(w1.size() + b1.size() + w2.size() + b2.size()); }
  // Flattened weights [w1 (column-major), b1, w2, b2] and back.
  Eigen::VectorXd weights() const;
  void set_weights(const Eigen::VectorXd& theta);
  // Random initial weights (Glorot-uniform), seeded.
  void initialize(int hidden_units, unsigned seed);

  // One step: x_{k+1} from x_k, x_{k-1}, x_{k-2} and u_k. No allocation.
  Vec6 predict(const Vec6& x0, const Vec6& x1, const Vec6& x2, const Vec6& u) const;
};

// The hash of a model's weights (common/hash.hpp): tells two trainings of the same plant apart.
std::string surrogate_hash(const NarxModel& model);

}  // namespace eyeplant
