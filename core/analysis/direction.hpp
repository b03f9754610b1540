// Duration and peak velocity by saccade direction within amplitude bins (001 Fig. 11; the seeds' saccades
// are faster vertically than horizontally).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "eyeplant/analysis/saccade_measures.hpp"

namespace eyeplant {

// Five amplitude bins (0-10, 10-20, 20-30, 30-40, >= 40 deg) by eight 45-deg direction sectors centred on
// 0, 45, ..., 180, ..., -45 deg: count, mean duration and mean peak velocity per cell; and, per amplitude bin
// and pooled over the bins that have both, the mean peak velocity of near-vertical saccades (sectors at
// +-90 deg) over that of near-horizontal ones (0 and 180 deg).
struct DirectionSector {
  double direction_deg = 0.0;  // the sector's centre
  int n = 0;
  double duration_ms = 0.0, peak_velocity_deg_s = 0.0;  // means; 0 in an empty sector
};
struct DirectionBin {
  double from_deg = 0.0, to_deg = 0.0;  // the amplitude bin (the last to 90 deg)
  std::array<DirectionSector, 8> sectors;
  std::optional<double> vertical_over_horizontal_peak_velocity;  // none without both kinds of saccade
};
struct DirectionDependence {
  std::array<DirectionBin, 5> bins;
  std::optional<double> vertical_over_horizontal_peak_velocity;  // pooled over the bins that have it
};
DirectionDependence direction_dependence(const std::vector<SaccadeMeasures>& m);

}  // namespace eyeplant
