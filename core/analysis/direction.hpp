// Duration and peak velocity by saccade direction within amplitude bins (001 Fig. 11; the seeds' saccades
// are faster vertically than horizontally).
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "analysis/saccade_measures.hpp"

namespace eyeplant {

// Five amplitude bins (0-10, 10-20, 20-30, 30-40, >= 40 deg) by eight 45-deg direction sectors centred on
// 0, 45, ..., 180, ..., -45 deg: count, mean duration and mean peak velocity per cell; and, per amplitude bin
// and pooled over the bins that have both, the mean peak velocity of near-vertical saccades (sectors at
// +-90 deg) over that of near-horizontal ones (0 and 180 deg).
nlohmann::json direction_dependence(const std::vector<SaccadeMeasures>& m);

}  // namespace eyeplant
