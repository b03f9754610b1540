#include "eyeplant/planners/basis.hpp"

#include <algorithm>
#include <cmath>

namespace eyeplant {

int basis_size(int duration_ms) { return static_cast<int>(std::ceil(duration_ms / 14.0)) + 1; }

Eigen::MatrixXd gaussian_basis(int duration_ms, int n) {
  const double spacing = n > 1 ? static_cast<double>(duration_ms) / (n - 1) : 1.0;
  Eigen::MatrixXd phi(n, duration_ms + 1);
  for (int t = 0; t <= duration_ms; ++t) {
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      const double z = (t - i * spacing) / spacing;
      phi(i, t) = std::exp(-z * z);
      sum += phi(i, t);
    }
    phi.col(t) /= sum;  // eq. 25: normalized
  }
  return phi;
}

Eigen::VectorXd resampled_weights(const Eigen::VectorXd& mu, int n) {
  const int m = static_cast<int>(mu.size()) / kCables;
  if (m == n) return mu;
  Eigen::VectorXd out(kCables * n);
  for (int i = 0; i < n; ++i) {
    const double pos = (n > 1 ? static_cast<double>(i) / (n - 1) : 1.0) * (m - 1);
    const int a = std::min(static_cast<int>(pos), std::max(m - 2, 0));
    const double f = m > 1 ? pos - a : 0.0;
    for (int c = 0; c < kCables; ++c)
      out(c * n + i) = (1.0 - f) * mu(c * m + a) + f * mu(c * m + std::min(a + 1, m - 1));
  }
  return out;
}

void weights_gradient(const Eigen::MatrixXd& phi, std::span<const Vec6> du, double* grad) {
  const Eigen::Index n = phi.rows();
  for (int ch = 0; ch < kCables; ++ch)
    for (Eigen::Index i = 0; i < n; ++i) {
      double s = 0.0;
      for (Eigen::Index t = 0; t < phi.cols(); ++t) s += du[static_cast<std::size_t>(t)](ch) * phi(i, t);
      grad[ch * n + i] = s;
    }
}

}  // namespace eyeplant
