// What an experiment returns, and the report step that renders it: run_experiment (experiments/experiment_run.hpp)
// keeps as it goes only what a resumed run reads back (saccades.csv, trajectories/, run.json) and the runs' samples
// (an experiment's CSV); summary.json, results.mat and figures/ are written here, from the result, by whoever ran it
// (`eyeplant experiment`, `execute`, `batch`, `sweep`, Python).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "eyeplant/analysis/experiment_results.hpp"
#include "eyeplant/report/gnuplot.hpp"

namespace eyeplant {

struct ExperimentResult {
  std::string experiment;                  // its name, or "goals" (a goals file)
  ExperimentData data;                     // a paradigm's SaccadeAnalysis of `records`, or the experiment's own result
  std::vector<SeedComparison> comparison;  // beside the seeds
  Headlines headlines;                     // what a sweep tabulates, when the experiment names its own (motor-noise)
  std::size_t planned = 0;                 // a paradigm's saccades, those whose plan failed included
  std::vector<SaccadeRecord> records;      // a paradigm's, as analysed (a measured run's filtered)
  nlohmann::json provenance = nlohmann::json::object();  // io/provenance: what made the run
};

// A paradigm's records as its result: their analysis, and its comparison beside the seeds' `paradigm` column.
ExperimentResult paradigm_result(const std::string& paradigm, std::vector<SaccadeRecord> records,
                                 const nlohmann::json& provenance = nlohmann::json::object());

struct ReportOptions {
  bool mat = true;  // DIR/results.mat: a paradigm's summary and per-saccade measures for MATLAB
  std::optional<FigureFormats> figures = FigureFormats::PngAndPdf;  // DIR/figures/ (gnuplot) with their data; none
  nlohmann::json extra = nlohmann::json::object();                  // keys added to summary.json (batch's tally)
};

// DIR/summary.json (every figure, each beside the seeds', and `provenance`), and as `o` asks results.mat and figures/.
void write_experiment_report(const std::filesystem::path& dir, const ExperimentResult& result,
                             const ReportOptions& o = {});

// What summary.json holds of `result`.
nlohmann::json summary_json(const ExperimentResult& result);

}  // namespace eyeplant
