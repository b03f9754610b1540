#include "eyeplant/analysis/fit_results.hpp"

#include <algorithm>
#include <cmath>

namespace eyeplant {

std::vector<FitColumnError> fit_column_errors(const FitProblem& s, const FitResult& r) {
  std::vector<FitColumnError> out;
  for (int c = 0; c < kFitColumnCount; ++c) {
    double sum = 0.0;
    int n = 0, failed = 0;
    for (std::size_t i = 0; i < s.rows.size(); ++i) {
      const double m = s.rows[i].measured[c], p = r.predictions[i].predicted[c];
      if (!std::isfinite(m)) continue;
      if (!std::isfinite(p)) {
        ++failed;
        continue;
      }
      sum += (p - m) * (p - m) / (m * m), ++n;
    }
    if (n + failed == 0) continue;
    FitColumnError e;
    e.column = c;
    e.fitted = std::find(s.fitted.begin(), s.fitted.end(), c) != s.fitted.end();
    e.rows = n + failed;
    e.failed = failed;
    if (n > 0) e.rms_relative_error = std::sqrt(sum / n);
    out.push_back(e);
  }
  return out;
}

std::size_t failed_saccades(const FitResult& r) {
  std::size_t failed = 0;
  for (const FitPrediction& p : r.predictions) failed += p.status != "ok";
  return failed;
}

}  // namespace eyeplant
