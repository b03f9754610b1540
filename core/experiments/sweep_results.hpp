// What a sweep found: one row per cell, its swept parameters and the headline figures of its experiment, read
// back from the cell's folder (its summary.json through io/summary_file, and saccades.csv), as DIR/sweep.csv,
// sweep.json and sweep.mat (io/sweep_json), and figures of every headline against every swept parameter
// (report/sweep_figures).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "eyeplant/analysis/experiment_results.hpp"
#include "eyeplant/io/sweep_spec_json.hpp"

namespace eyeplant {

// A paradigm's headlines: accuracy slopes and r^2, relative error, the main sequence's e, f, k, m and saturation,
// Listing's plane's width and tilt, straight and curved fractions, time to peak and its share of the duration by
// amplitude, saccades with slack, settled and failed saccades, plan time p50. Another experiment's: its
// comparison's figures.
Headlines cell_headlines(const std::filesystem::path& cell_dir);

// Every cell must be done. Returns how many rows (cells) it wrote.
std::size_t write_sweep_results(const std::filesystem::path& dir, const SweepSpec& spec);

}  // namespace eyeplant
