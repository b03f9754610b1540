// What an experiment returns, and the report step that renders it: run_experiment (experiments/experiment_run.hpp)
// keeps as it goes only what a resumed run reads back (saccades.csv, trajectories/, run.json) and the runs' samples
// (an experiment's CSV); summary.json, results.mat and figures/ are written here, from the result, by whoever ran it
// (`eyeplant experiment`, `execute`, `batch`, `sweep`, Python).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "eyeplant/analysis/experiment_results.hpp"
#include "eyeplant/execution/provenance.hpp"
#include "eyeplant/report/gnuplot.hpp"

namespace eyeplant {

struct ExperimentResult : ExperimentFindings {
  Provenance provenance;  // what made the run
};

// A paradigm's records as its result: their analysis, and its comparison beside the seeds' `paradigm` column.
ExperimentResult paradigm_result(const std::string& paradigm, std::vector<SaccadeRecord> records,
                                 const Provenance& provenance = {});

struct ReportOptions {
  bool mat = true;  // DIR/results.mat: a paradigm's summary and per-saccade measures for MATLAB
  std::optional<FigureFormats> figures = FigureFormats::PngAndPdf;  // DIR/figures/ (gnuplot) with their data; none
};

// DIR/summary.json (every figure, each beside the seeds', and `provenance`), and as `o` asks results.mat and figures/.
void write_experiment_report(const std::filesystem::path& dir, const ExperimentResult& result,
                             const ReportOptions& o = {});

}  // namespace eyeplant
