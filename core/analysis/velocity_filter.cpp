#include "eyeplant/analysis/velocity_filter.hpp"

#include <Eigen/Dense>

namespace eyeplant {

std::string velocity_filter_violation(const VelocityFilter& f) {
  if (!f.on()) return {};
  if (f.window < 3 || f.window % 2 == 0 || f.window > 1001)
    return "the velocity filter's window must be an odd number of samples, 3 to 1001";
  if (f.order < 1 || f.order >= f.window) return "the velocity filter's order must be at least 1 and below its window";
  return {};
}

namespace {
// Row j of the result: the weights that give the fitted polynomial's `derivative` at sample j of a window.
Eigen::MatrixXd sg_weights(int window, int order, int derivative) {
  const int half = window / 2;
  Eigen::MatrixXd v(window, order + 1);  // Vandermonde in the offset from the window's centre
  for (int i = 0; i < window; ++i)
    for (int p = 0; p <= order; ++p) v(i, p) = std::pow(static_cast<double>(i - half), p);
  const Eigen::MatrixXd fit = (v.transpose() * v).ldlt().solve(v.transpose());  // coefficients from the samples
  Eigen::MatrixXd w(window, window);
  for (int j = 0; j < window; ++j) {
    Eigen::RowVectorXd basis =
        Eigen::RowVectorXd::Zero(order + 1);  // d^derivative/dt^derivative of t^p at t = j - half
    const double t = static_cast<double>(j - half);
    for (int p = derivative; p <= order; ++p) {
      double c = 1.0;
      for (int k = 0; k < derivative; ++k) c *= p - k;
      basis(p) = c * std::pow(t, p - derivative);
    }
    w.row(j) = basis * fit;
  }
  return w;
}
}  // namespace

std::vector<double> savitzky_golay(const std::vector<double>& y, const VelocityFilter& f, int derivative) {
  const int n = static_cast<int>(y.size());
  if (!f.on() || n < f.window) return derivative == 0 ? y : std::vector<double>(y.size(), 0.0);
  const Eigen::MatrixXd w = sg_weights(f.window, f.order, derivative);
  const int half = f.window / 2;
  std::vector<double> out(y.size());
  for (int k = 0; k < n; ++k) {
    const int start = std::clamp(k - half, 0, n - f.window);  // the ends use the first and last windows
    double s = 0.0;
    for (int i = 0; i < f.window; ++i) s += w(k - start, i) * y[static_cast<std::size_t>(start + i)];
    out[static_cast<std::size_t>(k)] = s;
  }
  return out;
}

std::vector<Sample> filtered_samples(const std::vector<Sample>& samples, const VelocityFilter& f) {
  if (!f.on()) return samples;
  std::vector<Sample> out = samples;
  std::vector<double> y(samples.size());
  for (int c = 0; c < 6; ++c) {
    for (std::size_t k = 0; k < samples.size(); ++k) y[k] = c < 3 ? samples[k].r(c) : samples[k].omega(c - 3);
    const std::vector<double> s = savitzky_golay(y, f);
    for (std::size_t k = 0; k < samples.size(); ++k) (c < 3 ? out[k].r(c) : out[k].omega(c - 3)) = s[k];
  }
  return out;
}

}  // namespace eyeplant
