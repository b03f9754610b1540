// The torsion the plant's mechanics prefer. The seeds fit a Listing's plane tilted by -6.6 deg in the xy
// projection (001 eq. 11, a = -0.116) although the goals have zero torsion. They trace the tilt to
// asymmetries in the pulling directions (001 section 3.2). The optimal control trades the zero-torsion goal
// against effort, and MR is shorter than LR (000 section V). This experiment measures that preference
// statically. For each gaze direction of a grid it finds the torsion r_x at which holding the eye is
// cheapest: the minimum over r_x of ||u||^2 of the pretension (000 eq. 28, the pretension solver's own
// objective). It then fits eq. 11 through those orientations.
#pragma once

#include <filesystem>
#include <vector>

#include "eyeplant/analysis/experiment_results.hpp"
#include "eyeplant/pretension/pretension.hpp"

namespace eyeplant {

struct PreferredTorsionOptions {
  double range_deg = 20.0;  // azimuth and elevation from -range to +range
  double step_deg = 10.0;
  double torsion_span = 0.08;  // r_x searched in [-span, span] (half-radians)
  double tolerance = 1e-5;     // on r_x
};

// Per gaze: the preferred r_x and how much cheaper it holds than r_x = 0; the plane r_x = alpha r_y + beta
// r_z through the origin (as the saccades' Listing's plane is fitted); the grid as CSV into `dir`
// (preferred_torsion.csv).
PreferredTorsionResult preferred_torsion(const PretensionSolver& pretension, const std::filesystem::path& dir,
                                         const PreferredTorsionOptions& o = {});

// The plane's fit beside the seeds' saccade plane (the rows of compare_with_seeds, without a source).
std::vector<SeedComparison> compare_preferred_torsion_with_seeds(const PreferredTorsionResult& result);

}  // namespace eyeplant
