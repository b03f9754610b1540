// The files of an experiment's result (core/experiments/experiment_report.hpp): DIR/summary.json
// (experiment_json.hpp) and, for a paradigm, DIR/results.mat for MATLAB and GNU Octave (mat_file.hpp): the summary
// flattened, and `saccade_table`, a column per measure with a row per saccade.
#pragma once

#include <filesystem>

#include "eyeplant/analysis/experiment_results.hpp"
#include "eyeplant/execution/provenance.hpp"

namespace eyeplant {

// DIR/summary.json, and with `mat` results.mat when `findings` are a paradigm's analysis.
void write_experiment_summary(const std::filesystem::path& dir, const ExperimentFindings& findings,
                              const Provenance& provenance, bool mat);

}  // namespace eyeplant
