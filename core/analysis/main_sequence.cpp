#include "eyeplant/analysis/main_sequence.hpp"

#include <vector>

namespace eyeplant {

MainSequenceFit fit_main_sequence(std::span<const MainSequencePoint> saccades) {
  std::vector<double> r, d, vd;
  for (const MainSequencePoint& p : saccades)
    if (p.amplitude_deg > kMainSequenceMinAmplitudeDeg) {
      r.push_back(p.amplitude_deg);
      d.push_back(p.duration_ms);
      vd.push_back(p.peak_velocity_deg_s * p.duration_ms * 1e-3);
    }
  MainSequenceFit f{fit_line(r, d), fit_line(r, vd), std::nullopt};
  if (f.duration_ms.b > 0.0) f.saturation_deg_s = f.vpk_times_d_deg.b / (f.duration_ms.b * 1e-3);
  return f;
}

}  // namespace eyeplant
