#include "eyeplant/analysis/regression.hpp"

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace eyeplant {

namespace {
struct Moments {
  double mx = 0, my = 0, sxx = 0, syy = 0, sxy = 0;
  int n = 0;
  Moments(const std::vector<double>& x, const std::vector<double>& y) {
    if (x.size() != y.size()) throw std::invalid_argument("regression: x and y differ in length");
    n = static_cast<int>(x.size());
    for (int i = 0; i < n; ++i) mx += x[i], my += y[i];
    if (n > 0) mx /= n, my /= n;
    for (int i = 0; i < n; ++i) {
      sxx += (x[i] - mx) * (x[i] - mx);
      syy += (y[i] - my) * (y[i] - my);
      sxy += (x[i] - mx) * (y[i] - my);
    }
  }
};
}  // namespace

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  const Moments m(x, y);
  LineFit f;
  f.n = m.n;
  if (m.n < 2 || m.sxx <= 0.0) return f;
  f.b = m.sxy / m.sxx;
  f.a = m.my - f.b * m.mx;
  f.r2 = m.syy > 0.0 ? m.sxy * m.sxy / (m.sxx * m.syy) : 1.0;
  f.ci95_a[0] = f.ci95_a[1] = f.a;
  f.ci95_b[0] = f.ci95_b[1] = f.b;
  if (m.n < 3) return f;
  const double s2 = std::max(0.0, m.syy - f.b * m.sxy) / (m.n - 2);  // residual variance
  f.se_b = std::sqrt(s2 / m.sxx);
  f.se_a = std::sqrt(s2 * (1.0 / m.n + m.mx * m.mx / m.sxx));
  const double t = gsl_cdf_tdist_Pinv(0.975, m.n - 2);
  f.ci95_a[0] = f.a - t * f.se_a, f.ci95_a[1] = f.a + t * f.se_a;
  f.ci95_b[0] = f.b - t * f.se_b, f.ci95_b[1] = f.b + t * f.se_b;
  return f;
}

double correlation(const std::vector<double>& x, const std::vector<double>& y) {
  const Moments m(x, y);
  return m.sxx > 0.0 && m.syy > 0.0 ? m.sxy / std::sqrt(m.sxx * m.syy) : 0.0;
}

ZScoreFit fit_z_scores(const std::vector<double>& x1, const std::vector<double>& x2, const std::vector<double>& y) {
  ZScoreFit f;
  f.n = static_cast<int>(y.size());
  const Moments a(x1, y), b(x2, y), c(x1, x2);
  if (f.n < 4 || a.sxx <= 0.0 || b.sxx <= 0.0 || a.syy <= 0.0) return f;
  // normal equations of the standardized regression: [1 r12; r12 1] g = [r1y; r2y]
  const double r1y = a.sxy / std::sqrt(a.sxx * a.syy), r2y = b.sxy / std::sqrt(b.sxx * b.syy);
  const double r12 = c.sxy / std::sqrt(c.sxx * c.syy);
  const double det = 1.0 - r12 * r12;
  if (det <= 1e-12) return f;
  f.g1 = (r1y - r12 * r2y) / det;
  f.g2 = (r2y - r12 * r1y) / det;
  f.r2 = f.g1 * r1y + f.g2 * r2y;
  return f;
}

}  // namespace eyeplant
