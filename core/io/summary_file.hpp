// summary.json read back (the report step's, core/experiments/experiment_report.hpp) as a sweep tabulates it: its
// comparison rows, an experiment's own headlines, and a paradigm's headline figures under their column names.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "eyeplant/analysis/experiment_results.hpp"

namespace eyeplant {

struct SummaryFile {
  bool planned = false;  // it has `planned`: a paradigm's summary as batch writes it, with the figures below
  // accuracy slopes and r^2, relative error, the main sequence's e, f, k, m and saturation, Listing's plane's width and
  // tilt, straight and curved fractions, time to peak and its share by amplitude, saccades with slack (NaN: absent)
  Headlines paradigm_figures;
  std::optional<Headlines> headlines;      // an experiment's own (motor-noise), by name
  std::vector<SeedComparison> comparison;  // `ours` NaN where it was null
};

// Throws std::runtime_error naming the file when it is missing or not JSON.
SummaryFile read_summary_file(const std::filesystem::path& file);

}  // namespace eyeplant
