#include "eyeplant/surrogate/evaluation.hpp"

#include <cmath>

#include "eyeplant/common/rotation.hpp"

namespace eyeplant {

namespace {
struct Accumulator {
  Vec6 sse = Vec6::Zero(), sum = Vec6::Zero(), sum2 = Vec6::Zero();
  double n = 0.0;
  void add(const Vec6& truth, const Vec6& predicted) {
    sse += (predicted - truth).cwiseAbs2();
    sum += truth;
    sum2 += truth.cwiseAbs2();
    n += 1.0;
  }
  std::array<ComponentFit, 6> result() const {
    std::array<ComponentFit, 6> f;
    for (int i = 0; i < 6; ++i) {
      const double sst = sum2(i) - sum(i) * sum(i) / n;
      f[i].rmse = std::sqrt(sse(i) / n);
      f[i].r2 = 1.0 - sse(i) / sst;
    }
    return f;
  }
};

int region(const Vec3& r) {
  const double az = azimuth_deg(r), el = elevation_deg(r);
  const int h = az < -10.0 ? 0 : (az > 10.0 ? 2 : 1);
  const int v = el < -10.0 ? 0 : (el > 10.0 ? 2 : 1);
  return 3 * v + h;
}

const char* kRegionNames[9] = {"down-left", "down",    "down-right", "left",    "centre",
                               "right",     "up-left", "up",         "up-right"};
}  // namespace

NarxEvaluation evaluate_narx(const NarxModel& m, const TrainingData& test) {
  Accumulator one, free;
  std::array<double, 9> region_se{};
  std::array<int, 9> region_n{};
  double all_se = 0.0;
  for (const Sequence& s : test.episodes) {
    Vec6 p2 = s.x[0], p1 = s.x[1], p0 = s.x[2];  // free-run history x_{k-2}, x_{k-1}, x_k
    for (int k = 2; k < s.steps(); ++k) {
      one.add(s.x[k + 1], m.predict(s.x[k], s.x[k - 1], s.x[k - 2], s.u[k]));
      const Vec6 next = m.predict(p0, p1, p2, s.u[k]);
      p2 = p1;
      p1 = p0;
      p0 = next;
      free.add(s.x[k + 1], next);
      const int g = region(s.x[k + 1].head<3>());
      const double err_deg = 2.0 * (next.head<3>() - s.x[k + 1].head<3>()).norm() * kDegPerRad;
      region_se[g] += err_deg * err_deg;
      all_se += err_deg * err_deg;
      ++region_n[g];
    }
  }
  NarxEvaluation ev;
  ev.steps = static_cast<int>(one.n);
  ev.one_step = one.result();
  ev.free_run = free.result();
  ev.free_run_rms_deg = one.n > 0 ? std::sqrt(all_se / one.n) : 0.0;
  for (int g = 0; g < 9; ++g) {
    if (region_n[g] < 100) continue;
    const double rmse = std::sqrt(region_se[g] / region_n[g]);
    if (rmse > ev.worst_region_rmse_deg) {
      ev.worst_region_rmse_deg = rmse;
      ev.worst_region = kRegionNames[g];
      ev.worst_region_samples = region_n[g];
    }
  }
  return ev;
}

}  // namespace eyeplant
