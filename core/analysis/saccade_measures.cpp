#include "eyeplant/analysis/saccade_measures.hpp"

#include <algorithm>
#include <cmath>

#include "eyeplant/analysis/regression.hpp"

namespace eyeplant {

double curvature(const std::vector<double>& h, const std::vector<double>& v) {
  if (h.size() < 2) return 0.0;
  const double dh = h.back() - h.front(), dv = v.back() - v.front();
  const double len = std::hypot(dh, dv);
  if (len <= 0.0) return 0.0;
  const double c = dh / len, s = dv / len;  // eq. 9: rotate the translated path onto the horizontal axis
  double worst = 0.0;
  for (std::size_t k = 0; k < h.size(); ++k) {
    const double perp = -s * (h[k] - h.front()) + c * (v[k] - v.front());
    if (std::abs(perp) > std::abs(worst)) worst = perp;
  }
  return -worst / len;
}

SaccadeMeasures measure_saccade(const std::vector<Sample>& x, double threshold) {
  SaccadeMeasures m;
  if (x.size() < 3) return m;
  std::size_t peak = 0;
  for (std::size_t k = 0; k < x.size(); ++k)
    if (x[k].omega.norm() > x[peak].omega.norm()) peak = k;
  const double vmax = x[peak].omega.norm();
  std::size_t on = peak, off = peak;
  while (on > 0 && x[on - 1].omega.norm() >= threshold * vmax) --on;
  while (off + 1 < x.size() && x[off + 1].omega.norm() >= threshold * vmax) ++off;
  const double dt = x[1].t_ms - x[0].t_ms;
  m.onset = static_cast<int>(on);
  m.offset = static_cast<int>(off);
  m.duration_ms = static_cast<double>(off - on) * dt;
  m.peak_velocity_deg_s = vmax * kDegPerRad;
  m.time_to_peak_ms = static_cast<double>(peak - on) * dt;
  std::vector<double> h, v, hd, vd;
  for (std::size_t k = on; k <= off; ++k) h.push_back(azimuth_deg(x[k].r)), v.push_back(elevation_deg(x[k].r));
  m.dh_deg = h.back() - h.front();
  m.dv_deg = v.back() - v.front();
  m.amplitude_deg = std::hypot(m.dh_deg, m.dv_deg);
  m.direction_deg = std::atan2(m.dv_deg, m.dh_deg) * kDegPerRad;
  m.curvature = curvature(h, v);
  // velocity profiles of the components, each signed along its own movement
  for (std::size_t k = 1; k < h.size(); ++k) {
    hd.push_back((h[k] - h[k - 1]) * (m.dh_deg >= 0 ? 1.0 : -1.0));
    vd.push_back((v[k] - v[k - 1]) * (m.dv_deg >= 0 ? 1.0 : -1.0));
  }
  m.hv_velocity_correlation = correlation(hd, vd);
  for (std::size_t k = 0; k < hd.size(); ++k) {
    m.peak_h_deg_s = std::max(m.peak_h_deg_s, hd[k] * 1e3 / dt);
    m.peak_v_deg_s = std::max(m.peak_v_deg_s, vd[k] * 1e3 / dt);
  }
  m.start_h_deg = azimuth_deg(x.front().r);
  return m;
}

Vec3 resting_orientation(const std::vector<Sample>& s, std::size_t n) {
  n = std::min(n, s.size());
  Vec3 sum = Vec3::Zero();
  for (std::size_t k = s.size() - n; k < s.size(); ++k) sum += s[k].r;
  return n > 0 ? Vec3(sum / static_cast<double>(n)) : Vec3::Zero();
}

}  // namespace eyeplant
