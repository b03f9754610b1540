// The figures of a paradigm run (001 section 2.3): end points against targets, the main sequence, Listing's
// plane in two projections, the curvature histogram, speed profiles, the commands of the largest saccade,
// cross-coupling against direction (eq. 12), peak velocity by direction (Fig. 11) and against the start
// position (eq. 16). The data files they read are written beside them.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "analysis/population.hpp"

namespace eyeplant {

// Into DIR (created): measures.dat, samples.dat, velocity.dat, commands.dat and one NAME.gp / NAME.png per figure;
// `summary` is analyze_saccades of the same records (the fitted main sequence draws the common-source model).
void write_paradigm_figures(const std::filesystem::path& dir, const std::vector<SaccadeRecord>& records,
                            const nlohmann::json& summary);

}  // namespace eyeplant
