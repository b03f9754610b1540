// An analysis of executed saccades (analysis/population.hpp) as summary.json and results.mat carry it: each fit's
// coefficients under the names the seeds give them (e, f of D = e + f R; k, m of Vpk D = k + m R; a, b otherwise),
// with their standard errors and 95 % intervals; an absent figure (no saturation, no initial-position effect) as null.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "eyeplant/analysis/population.hpp"

namespace eyeplant {

nlohmann::json analysis_json(const SaccadeAnalysis& a);
nlohmann::json corrective_saccades_json(const CorrectiveSaccades& c);
// Rows of {property, ours, seeds, gap, unit, source}; a worded bound has its words as `seeds` and no gap, a row
// without a source no `source`.
nlohmann::json comparison_json(const std::vector<SeedComparison>& rows);
// Its rows back (a null `ours`, NaN when written, as NaN; the gap is ours - seeds again).
std::vector<SeedComparison> comparison_from_json(const nlohmann::json& rows);

}  // namespace eyeplant
