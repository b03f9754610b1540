// The main sequence (001 eq. 7): duration D = e + f R and Vpk D = k + m R (Vpk in deg/s, D in s) against the amplitude
// R, with the saturation velocity m / f (001 eq. 8); written once for every experiment that reports it.
#pragma once

#include <optional>
#include <span>

#include "eyeplant/analysis/regression.hpp"

namespace eyeplant {

struct MainSequencePoint {
  double amplitude_deg = 0.0, duration_ms = 0.0, peak_velocity_deg_s = 0.0;
};

// Saccades of 1 deg or less are left out: their durations are set by the velocity threshold, not the amplitude.
inline constexpr double kMainSequenceMinAmplitudeDeg = 1.0;

struct MainSequenceFit {
  LineFit duration_ms;      // a = e (ms), b = f (ms/deg)
  LineFit vpk_times_d_deg;  // a = k, b = m (deg)
  // m / f in deg/s; none where the duration does not grow with the amplitude (f <= 0, or too few saccades)
  std::optional<double> saturation_deg_s;
};

MainSequenceFit fit_main_sequence(std::span<const MainSequencePoint> saccades);

}  // namespace eyeplant
