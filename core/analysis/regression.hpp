// Least-squares line y = a + b x with its coefficient of determination, Pearson's correlation, and the
// two-predictor regression on z-scores.
#pragma once

#include <vector>

namespace eyeplant {

// With the standard errors of a and b and their 95 % confidence intervals (Student's t on n - 2 degrees of
// freedom; zero widths below n = 3, where the residual variance has no degrees of freedom).
struct LineFit {
  double a = 0.0, b = 0.0, r2 = 0.0;
  double se_a = 0.0, se_b = 0.0;
  double ci95_a[2] = {0.0, 0.0}, ci95_b[2] = {0.0, 0.0};
  int n = 0;
};

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);
double correlation(const std::vector<double>& x, const std::vector<double>& y);

// Least squares on z-scores (z = (x - mean) / SD): y^ = g1 x1^ + g2 x2^, the form of 001 eq. 16, with the
// coefficient of determination; all zero when a variable does not vary or n < 4.
struct ZScoreFit {
  double g1 = 0.0, g2 = 0.0, r2 = 0.0;
  int n = 0;
};
ZScoreFit fit_z_scores(const std::vector<double>& x1, const std::vector<double>& x2, const std::vector<double>& y);

}  // namespace eyeplant
