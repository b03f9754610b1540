#include "eyeplant/surrogate/narx.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

#include "eyeplant/common/hash.hpp"

namespace eyeplant {

Eigen::VectorXd NarxModel::weights() const {
  Eigen::VectorXd t(weight_count());
  Eigen::Index o = 0;
  t.segment(o, w1.size()) = Eigen::Map<const Eigen::VectorXd>(w1.data(), w1.size());
  o += w1.size();
  t.segment(o, b1.size()) = b1;
  o += b1.size();
  t.segment(o, w2.size()) = Eigen::Map<const Eigen::VectorXd>(w2.data(), w2.size());
  o += w2.size();
  t.segment(o, 6) = b2;
  return t;
}

void NarxModel::set_weights(const Eigen::VectorXd& t) {
  if (t.size() != weight_count()) throw std::invalid_argument("NARX: wrong number of weights");
  Eigen::Index o = 0;
  Eigen::Map<Eigen::VectorXd>(w1.data(), w1.size()) = t.segment(o, w1.size());
  o += w1.size();
  b1 = t.segment(o, b1.size());
  o += b1.size();
  Eigen::Map<Eigen::VectorXd>(w2.data(), w2.size()) = t.segment(o, w2.size());
  o += w2.size();
  b2 = t.segment(o, 6);
}

void NarxModel::initialize(int hidden_units, unsigned seed) {
  if (hidden_units < 1 || hidden_units > kNarxMaxHidden)
    throw std::invalid_argument("NARX: hidden units must be 1 to " + std::to_string(kNarxMaxHidden));
  hidden = hidden_units;
  std::mt19937 rng(seed);
  const double a1 = std::sqrt(6.0 / (kNarxInputs + hidden)), a2 = std::sqrt(6.0 / (hidden + 6));
  std::uniform_real_distribution<double> d1(-a1, a1), d2(-a2, a2);
  w1.resize(hidden, kNarxInputs);
  w2.resize(6, hidden);
  for (Eigen::Index i = 0; i < w1.size(); ++i) w1.data()[i] = d1(rng);
  for (Eigen::Index i = 0; i < w2.size(); ++i) w2.data()[i] = d2(rng);
  b1 = Eigen::VectorXd::Zero(hidden);
  b2.setZero();
}

Vec6 NarxModel::predict(const Vec6& x0, const Vec6& x1, const Vec6& x2, const Vec6& u) const {
  Eigen::Matrix<double, kNarxInputs, 1> z;
  z << x0, x1, x2, u;
  z = (z - in_mean).cwiseQuotient(in_scale);
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kNarxMaxHidden, 1> h = w1 * z + b1;
  h = fast_tanh(h.array()).matrix();
  return x0 + out_scale.cwiseProduct(w2 * h + b2);
}

std::string surrogate_hash(const NarxModel& model) {
  const Eigen::VectorXd w = model.weights();
  return hash_hex(
      std::string_view(reinterpret_cast<const char*>(w.data()), static_cast<std::size_t>(w.size()) * sizeof(double)));
}

}  // namespace eyeplant
