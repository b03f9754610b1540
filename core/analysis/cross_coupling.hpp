// Component cross-coupling against the common-source model (001 eq. 12) and the effect of the initial
// eye position on peak velocity (001 eq. 16), on the measures of executed saccades.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "eyeplant/analysis/saccade_measures.hpp"

namespace eyeplant {

// The vectorial main sequence of eq. 7, Vpk(R) = (k + m R) / (e + f R), with e and f in seconds.
struct MainSequence {
  double e_s = 0.0, f_s = 0.0, k = 0.0, m = 0.0;
  double peak_velocity(double amplitude_deg) const;
};

// Eq. 12: each component's peak velocity against three predictions from one main sequence: the common-source
// model as derived from eq. 7 (the vector's main sequence decomposed, V_H = cos(Phi) Vpk(dH / cos(Phi))), the
// same as printed in 001 eq. 12 (V_H = cos(Phi) Vpk(dH); the printed form drops the cos(Phi) that R = dH / cos(Phi)
// puts into the denominator), and the independent-control model (V_H = Vpk(dH), whatever the direction).
// Per component: the RMS error of each model and which fits best, over oblique saccades (more than 10 deg from
// both axes: near an axis the models agree); components smaller than min_component_deg (noise) are left out.
struct ComponentCoupling {
  int n = 0;  // the oblique saccades' components counted; the rest is zero without any
  double rms_common_source_deg_s = 0.0, rms_printed_eq12_deg_s = 0.0, rms_independent_deg_s = 0.0;
  double r_common_source = 0.0;  // observed against the common source's prediction
  std::string best;              // "common source", "common source (as printed)" or "independent"
};
struct CrossCoupling {
  ComponentCoupling horizontal, vertical;
};
CrossCoupling cross_coupling(const std::vector<SaccadeMeasures>& m, const MainSequence& ms,
                             double min_component_deg = 2.0);

// Eq. 16 on the horizontal saccades (direction within 10 deg of the horizontal axis) of at least min_amplitude_deg:
// z-scored peak velocity regressed on the z-scored amplitude alone (g_R1) and on amplitude and initial position
// (g_R2, g_Hon), with r^2 of both and the F statistic of adding the position. The initial position is signed
// positive when the eye starts on the side opposite to the movement (001 Fig. 12: leftward saccades are faster
// from the right), so that one sign serves both directions. Null when the start positions vary by less than
// min_position_sd_deg (SD), as in a zero-initial paradigm, where the fit would be of noise: none then.
struct InitialPositionEffect {
  int n = 0;
  double g_R1 = 0.0, r2_amplitude = 0.0;                            // amplitude alone
  double g_R2 = 0.0, g_Hon = 0.0, r2_amplitude_and_position = 0.0;  // amplitude and initial position
  double F_position = 0.0;                                          // of adding the position
};
std::optional<InitialPositionEffect> initial_position_effect(const std::vector<SaccadeMeasures>& m,
                                                             double min_amplitude_deg = 6.0,
                                                             double min_position_sd_deg = 1.0);

}  // namespace eyeplant
