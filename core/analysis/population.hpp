// The analyses of 001 section 2.3 over a set of executed saccades, on their physics trajectories:
// accuracy regressions (eq. 6) and relative error; main sequence D = e + f R and Vpk D = k + m R (eq. 7) with
// the saturation m / f (eq. 8); Listing's plane (eq. 11) with its width and tilt and the torsion by amplitude
// (000 Table III); curvature (eqs. 9-10) and its histogram; the correlation of the horizontal and vertical
// velocity of oblique saccades; cross-coupling (eq. 12), duration and velocity by direction (Fig. 11) and
// the initial-position effect (eq. 16);
// muscle-pair correlations of the command changes; time to peak velocity.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "eyeplant/analysis/cross_coupling.hpp"
#include "eyeplant/analysis/direction.hpp"
#include "eyeplant/analysis/main_sequence.hpp"
#include "eyeplant/analysis/saccade_measures.hpp"

namespace eyeplant {

struct SaccadeRecord {
  std::string name;
  Vec3 start = Vec3::Zero(), goal = Vec3::Zero();
  std::vector<Sample> samples;  // the physics run, 1 ms
  std::vector<Vec6> commands;   // what drove it, one per sample
  bool feedback = false;        // a robot's run, corrected by the plan's gains
  // A primary saccade's corrective saccades, in order (goal: the aim each was planned to). The analyses are the
  // primaries'; corrective_saccades() counts these apart.
  std::vector<SaccadeRecord> corrections;
};

struct ListingFit {
  double alpha = 0.0, beta = 0.0;  // r_x = alpha r_y + beta r_z
  double width_deg = 0.0;          // SD of the r_x residual, x 360 / pi
  // standard errors and 95 % intervals of alpha and beta, counting `independent` observations (the samples of
  // one saccade are far from independent: each saccade counts once)
  double se_alpha = 0.0, se_beta = 0.0;
  double ci95_alpha[2] = {0.0, 0.0}, ci95_beta[2] = {0.0, 0.0};
  int n = 0, independent = 0;
};

// Least squares through the origin over every sample of every saccade.
ListingFit fit_listing_plane(const std::vector<SaccadeRecord>& saccades);
// The same through a set of orientations, of which `independent` are (0: all of them).
ListingFit fit_listing_plane(const std::vector<Vec3>& orientations, int independent = 0);

// The primary position (azimuth, elevation in deg of 001 eq. 6) of the plane r_x = alpha r_y + beta r_z. Measured from
// a reference other than the primary position, a displacement plane's normal n = (1, -alpha, -beta) lies halfway
// between the reference's line of sight and the primary one (the half-angle rule of displacement planes, Tweed and
// Vilis 1990): the primary position is the turn of e_x by twice the angle to n about e_x x n, the rotation vector
// tan(angle) (e_x x n) / |e_x x n| = (0, beta, -alpha): azimuth 2 atan(alpha), elevation -2 atan(beta).
std::array<double, 2> primary_position_deg(double alpha, double beta);

// Corrective saccades as the oculomotor literature counts them (issue 31; Chen-Harris et al. 2008): apart from the
// primaries, whose figures the main sequence and the accuracy are. How many primaries were corrected and how many
// corrective saccades followed each (mean, max, a histogram by count), how many saccades ran with feedback, and
// where the eye came to rest (resting_orientation) against the primary's target, in azimuth and elevation (001 eq. 6,
// as the accuracy): after the primary and after its last correction, p50 and max in deg (none without saccades).
struct P50Max {
  std::optional<double> p50, max;
};
struct CorrectiveSaccades {
  std::size_t primary_saccades = 0, corrected_primaries = 0, corrective_saccades = 0;
  double per_primary_mean = 0.0;
  std::size_t per_primary_max = 0;
  std::vector<int> per_primary_histogram;  // primaries by their number of corrective saccades
  std::size_t saccades_with_feedback = 0;
  P50Max primary_error_deg, final_error_deg;
};
CorrectiveSaccades corrective_saccades(const std::vector<SaccadeRecord>& primaries);

// eq. 6: the final azimuth and elevation against the target's, the SD of their errors and the relative error.
struct Accuracy {
  LineFit azimuth, elevation;
  double error_sd_azimuth_deg = 0.0, error_sd_elevation_deg = 0.0, relative_error = 0.0;
};
// Time to peak velocity against amplitude, its share of the duration, and both in 5 deg bins around 5, .., 30 deg.
struct SkewnessBin {
  int amplitude_deg = 0;  // the bin's centre
  std::size_t n = 0;
  double time_to_peak_ms = 0.0, time_to_peak_over_duration = 0.0;
};
struct Skewness {
  LineFit time_to_peak_ms;
  double time_to_peak_over_duration = 0.0;
  std::vector<SkewnessBin> by_amplitude;
};
// eq. 11 and the deviation from the plane by amplitude bin (000 Table III).
struct ListingDeviation {
  double from_deg = 0.0, to_deg = 0.0, sd_deg = 0.0, max_deg = 0.0;
  std::size_t samples = 0;
};
struct ListingPlane {
  ListingFit fit;
  double tilt_xy_deg = 0.0, tilt_xz_deg = 0.0;
  std::array<double, 2> primary_position_deg{};
  std::vector<ListingDeviation> by_amplitude;
};
// eqs. 9-10: straight |C| < 0.03, curved |C| > 0.15, a histogram in 0.05 bins over [-0.5, 0.5].
struct Curvature {
  double straight_fraction = 0.0, curved_fraction = 0.0;
  std::array<int, 20> histogram{};
};
// The correlation of horizontal and vertical velocity of oblique saccades (more than 20 deg from both axes).
struct HvVelocityCorrelation {
  std::size_t oblique_saccades = 0;
  double mean = 0.0, sd = 0.0;
};
// Correlations over saccades of the command change from start to end, per muscle pair.
struct Synergies {
  double lr_mr = 0.0, sr_ir = 0.0, so_io = 0.0, sr_io = 0.0, so_ir = 0.0;
};

// Every analysis over the primary saccades, and their corrective saccades counted apart. core/io/analysis_json
// writes it (summary.json, results.mat).
struct SaccadeAnalysis {
  std::size_t saccades = 0;
  Accuracy accuracy;
  MainSequenceFit main_sequence;  // on the velocity-threshold durations (eq. 7) and the saturation (eq. 8)
  CrossCoupling cross_coupling;
  std::optional<InitialPositionEffect> initial_position;
  DirectionDependence by_direction;
  Skewness skewness;
  ListingPlane listing_plane;
  Curvature curvature;
  HvVelocityCorrelation hv_velocity_correlation;
  Synergies synergies;
  int saccades_with_slack = 0;
  CorrectiveSaccades corrective_saccades;
};
SaccadeAnalysis analyze_saccades(const std::vector<SaccadeRecord>& saccades);

// A figure of an analysis beside what the seeds report (../shared/design/VALIDATION.md): a number (gap = ours -
// seeds) or a worded bound ("< 1"); `source` names the paper, equation or table, and the paradigm the seeds' figure
// was measured in.
struct SeedComparison {
  std::string property;
  double ours = 0.0;
  std::optional<double> seeds;
  std::string seeds_worded;  // when there is no number
  std::string unit, source;
};
// `paradigm` selects the seeds' column (zero-initial, continuous, ...).
std::vector<SeedComparison> compare_with_seeds(const SaccadeAnalysis& a, const std::string& paradigm);

}  // namespace eyeplant
