#include "eyeplant/analysis/cross_coupling.hpp"

#include <algorithm>
#include <cmath>

#include "eyeplant/analysis/regression.hpp"

namespace eyeplant {

double MainSequence::peak_velocity(double r) const {
  const double d = e_s + f_s * r;
  return d > 0.0 ? (k + m * r) / d : 0.0;
}

namespace {
struct ModelErrors {
  double cs = 0.0, printed = 0.0, independent = 0.0;
  int n = 0;
  std::vector<double> observed, predicted;
};

ComponentCoupling component(const ModelErrors& e) {
  if (e.n == 0) return {};
  const double cs = std::sqrt(e.cs / e.n), pr = std::sqrt(e.printed / e.n), ind = std::sqrt(e.independent / e.n);
  const char* best = cs <= pr && cs <= ind ? "common source" : pr <= ind ? "common source (as printed)" : "independent";
  return {e.n, cs, pr, ind, correlation(e.observed, e.predicted), best};
}
}  // namespace

CrossCoupling cross_coupling(const std::vector<SaccadeMeasures>& meas, const MainSequence& ms,
                             double min_component_deg) {
  ModelErrors h, v;
  const double off_axis = std::sin(10.0 * kPi / 180.0);
  for (const SaccadeMeasures& x : meas) {
    if (x.amplitude_deg <= 1.0) continue;
    const double phi = x.direction_deg * kPi / 180.0;
    const double c = std::abs(std::cos(phi)), s = std::abs(std::sin(phi));
    if (c < off_axis || s < off_axis) continue;  // near an axis the three models agree
    auto add = [&](ModelErrors& e, double component, double share, double observed) {
      if (component < min_component_deg) return;
      const double cs = share * ms.peak_velocity(component / share), printed = share * ms.peak_velocity(component),
                   ind = ms.peak_velocity(component);
      e.cs += (observed - cs) * (observed - cs);
      e.printed += (observed - printed) * (observed - printed);
      e.independent += (observed - ind) * (observed - ind);
      e.observed.push_back(observed);
      e.predicted.push_back(cs);
      ++e.n;
    };
    add(h, std::abs(x.dh_deg), c, x.peak_h_deg_s);
    add(v, std::abs(x.dv_deg), s, x.peak_v_deg_s);
  }
  return {component(h), component(v)};
}

std::optional<InitialPositionEffect> initial_position_effect(const std::vector<SaccadeMeasures>& meas,
                                                             double min_amplitude_deg, double min_position_sd_deg) {
  std::vector<double> amp, pos, vpk;
  const double off_axis = std::sin(10.0 * kPi / 180.0);
  for (const SaccadeMeasures& x : meas) {
    if (x.amplitude_deg < min_amplitude_deg || std::abs(std::sin(x.direction_deg * kPi / 180.0)) > off_axis) continue;
    amp.push_back(std::abs(x.dh_deg));
    pos.push_back(x.dh_deg >= 0.0 ? -x.start_h_deg : x.start_h_deg);
    vpk.push_back(x.peak_velocity_deg_s);
  }
  // start positions that hardly vary (a zero-initial paradigm measured on a robot) would fit noise
  double mean = 0.0, var = 0.0;
  for (double p : pos) mean += p / static_cast<double>(pos.size());
  for (double p : pos) var += (p - mean) * (p - mean) / static_cast<double>(std::max<std::size_t>(1, pos.size() - 1));
  if (pos.size() < 4 || std::sqrt(var) < min_position_sd_deg) return std::nullopt;
  const ZScoreFit both = fit_z_scores(amp, pos, vpk);
  if (both.n < 4 || both.r2 == 0.0) return std::nullopt;
  const double g1 = correlation(amp, vpk);  // the one-predictor regression on z-scores: its slope is r
  const double f_added = (both.r2 - g1 * g1) / std::max(1e-12, (1.0 - both.r2) / (both.n - 3));
  return InitialPositionEffect{both.n, g1, g1 * g1, both.g1, both.g2, both.r2, f_added};
}

}  // namespace eyeplant
