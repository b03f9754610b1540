// What a fit (`eyeplant fit`, core/experiments/fit.hpp) compares and finds, as typed values: the measured rows, the
// free parameters, the predictions and the fitted values with their intervals. They live here, below io, so that io
// writes them (fit.json and table.csv, core/io/fit_json) and the experiments layer fits them.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace eyeplant {

// The measures a fit compares, per saccade (analysis/saccade_measures.hpp: 10 % of the peak speed).
inline constexpr std::array<const char*, 3> kFitColumns = {"duration_ms", "peak_velocity_deg_s", "time_to_peak_ms"};
inline constexpr int kFitColumnCount = static_cast<int>(kFitColumns.size());
using FitMeasures = std::array<double, kFitColumnCount>;  // NaN: not measured (an empty cell) or not predicted

// A failed saccade counts as this relative error in every fitted column (a finite penalty, so that the optimizer
// moves away from failures without leaving NLopt's arithmetic).
inline constexpr double kFailedSaccadeError = 10.0;

struct FitRow {
  double amplitude_deg = 0.0, direction_deg = 0.0;  // direction: atan2(elevation, azimuth) of the movement
  double start_az_deg = 0.0, start_el_deg = 0.0;
  FitMeasures measured{};
};

struct FitParameter {
  std::string name;  // as a sweep's grid names it
  double low = 0.0, high = 0.0, start = 0.0;
  bool whole = false;  // the window, or a plant field the seeds' configuration holds as a whole number
};

// What a fit compares and how it searches (the typed part of its spec, core/io/fit_spec_json.hpp).
struct FitProblem {
  std::string data_file, data_hash;  // the hash of the data's bytes
  std::vector<FitRow> rows;          // every column read; the fit's objective reads only `fitted`
  std::vector<int> fitted;           // indices into kFitColumns
  std::vector<FitParameter> free;    // in the spec's order
  int max_evaluations =
      300;                // of the optimizer (the intervals' profiles come on top); 1: the start's predictions alone
  bool intervals = true;  // the 95 % profile intervals
  double xtol = 1e-4;     // relative to each parameter's range
};

struct FitPrediction {
  std::string status = "ok";   // the plan's status, or why it has no measures
  double amplitude_deg = 0.0;  // of the executed movement, from the start to the run's end
  FitMeasures predicted{};     // NaN when the saccade failed
};

struct FitInterval {
  double low = 0.0, high = 0.0;
  bool at_low_bound = false, at_high_bound = false;  // the profile stayed below the threshold up to that bound
};

struct FitResult {
  std::vector<double> start, optimum;
  double objective_start = 0.0, objective_optimum = 0.0;
  std::vector<FitPrediction> predictions;  // at the optimum
  int residuals = 0;                       // N: the measured values the objective compares
  std::string intervals_note;              // why there are none, when there are none
  double threshold = 0.0;                  // the profile's: J* (1 + F(0.95; 1, N - p) / (N - p))
  std::vector<FitInterval> intervals;      // per free parameter (empty without)
  std::size_t calls = 0, reused = 0, computed = 0, calls_for_intervals = 0;
  double seconds_computing = 0.0;
};

// One column's errors at the optimum, over the rows that measure it.
struct FitColumnError {
  int column = 0;       // index into kFitColumns
  bool fitted = false;  // or only predicted
  int rows = 0, failed = 0;
  std::optional<double> rms_relative_error;  // of the rows whose saccade did not fail (none: all failed)
};

// Per column the data measures (in kFitColumns' order): the RMS relative error (predicted - measured) / measured.
std::vector<FitColumnError> fit_column_errors(const FitProblem& problem, const FitResult& result);
// The saccades that failed at the optimum.
std::size_t failed_saccades(const FitResult& result);

}  // namespace eyeplant
