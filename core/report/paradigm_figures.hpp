// The figures of a paradigm run (001 section 2.3): end points against targets, the main sequence, Listing's
// plane in two projections, the curvature histogram, speed profiles, the commands of the largest saccade,
// cross-coupling against direction (eq. 12), peak velocity by direction (Fig. 11) and against the start
// position (eq. 16). The data files they read are written beside them.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "eyeplant/analysis/population.hpp"
#include "eyeplant/report/gnuplot.hpp"

namespace eyeplant {

// Into DIR (created), in its formats: measures.dat, samples.dat, velocity.dat, commands.dat and one NAME.gp / NAME.png
// per figure; `analysis` is analyze_saccades of the same records (the fitted main sequence draws the common-source
// model); `paradigm` picks the seeds' main sequence drawn beside it (zero-initial or continuous; empty: continuous).
void write_paradigm_figures(const FigureFolder& dir, const std::vector<SaccadeRecord>& records,
                            const SaccadeAnalysis& analysis, const std::string& paradigm);

}  // namespace eyeplant
