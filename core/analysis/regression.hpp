// Least-squares line y = a + b x with its coefficient of determination, and Pearson's correlation.
#pragma once

#include <vector>

namespace eyeplant {

struct LineFit {
  double a = 0.0, b = 0.0, r2 = 0.0;
  int n = 0;
};

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);
double correlation(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace eyeplant
