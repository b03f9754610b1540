// The analyses of 001 section 2.3 over a set of executed saccades, on their physics trajectories:
// accuracy regressions (eq. 6) and relative error; main sequence D = e + f R and Vpk D = k + m R (eq. 7) with
// the saturation m / f (eq. 8); Listing's plane (eq. 11) with its width and tilt and the torsion by amplitude
// (000 Table III); curvature (eqs. 9-10) and its histogram; the correlation of the horizontal and vertical
// velocity of oblique saccades; cross-coupling (eq. 12), duration and velocity by direction (Fig. 11) and
// the initial-position effect (eq. 16);
// muscle-pair correlations of the command changes; time to peak velocity.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/saccade_measures.hpp"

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

// Every analysis over the primary saccades, and their corrective saccades counted apart (corrective_saccades()).
nlohmann::json analyze_saccades(const std::vector<SaccadeRecord>& saccades);

// Corrective saccades as the oculomotor literature counts them (issue 31; Chen-Harris et al. 2008): apart from the
// primaries, whose figures the main sequence and the accuracy are. How many primaries were corrected and how many
// corrective saccades followed each (mean, max, a histogram by count), how many saccades ran with feedback, and
// where the eye came to rest (resting_orientation) against the primary's target, in azimuth and elevation (001 eq. 6,
// as the accuracy): after the primary and after its last correction, p50 and max in deg.
nlohmann::json corrective_saccades(const std::vector<SaccadeRecord>& primaries);

// Each figure of `summary` beside what the seeds report (../shared/design/VALIDATION.md), as rows of
// {property, ours, seeds, gap, unit, source}; `paradigm` selects the seeds' column (zero-initial, continuous, ...), and
// `source` names the paper, equation or table, and the paradigm the seeds' figure was measured in.
nlohmann::json compare_with_seeds(const nlohmann::json& summary, const std::string& paradigm);

}  // namespace eyeplant
