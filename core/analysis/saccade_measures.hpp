// Measures of one executed saccade from its physics samples (001 section 2.3): onset and offset where the
// speed crosses 10 % of its peak (000), amplitude and direction of the movement (eq. 7), curvature
// (eqs. 9-10), the correlation of the horizontal and vertical velocity profiles, and the time to peak.
#pragma once

#include <vector>

#include "eyeplant/sim/simulation.hpp"

namespace eyeplant {

struct SaccadeMeasures {
  int onset = 0, offset = 0;  // sample indices
  double duration_ms = 0.0;   // offset - onset
  double peak_velocity_deg_s = 0.0;
  double time_to_peak_ms = 0.0;       // from onset
  double dh_deg = 0.0, dv_deg = 0.0;  // horizontal / vertical components of the movement (azimuth, elevation)
  double amplitude_deg = 0.0;         // R = sqrt(dH^2 + dV^2)
  double peak_h_deg_s = 0.0, peak_v_deg_s = 0.0;  // peak speed of each component along its own movement
  double start_h_deg = 0.0;                       // azimuth of the first sample, where the eye starts (H_ON of eq. 16)
  double direction_deg = 0.0;                     // Phi = atan2(dV, dH)
  double curvature = 0.0;                         // C of eq. 10, signed as 001 says (see below)
  double hv_velocity_correlation = 0.0;
};

// Curvature of a path in the (azimuth, elevation) plane (eqs. 9-10): the largest perpendicular deviation
// from the chord, over the chord's length, negative when it lies to the left of the direction of motion,
// so that a rightward semicircle bulging upward gives C = -0.5 (001), in every direction.
double curvature(const std::vector<double>& h, const std::vector<double>& v);

SaccadeMeasures measure_saccade(const std::vector<Sample>& samples, double threshold = 0.1);
// Where the eye came to rest: the mean orientation of the run's last `n` samples (a measured run's end, which one
// noisy sample of a coil-like sensor would misstate). Zero for no samples.
Vec3 resting_orientation(const std::vector<Sample>& samples, std::size_t n = 20);

}  // namespace eyeplant
