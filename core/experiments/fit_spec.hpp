// What `eyeplant fit SPEC.json` fits (docs/fit.md): a table of measured saccades, the columns the fit uses, the
// planner, the free parameters with their bounds and the fixed ones, by the names a sweep's grid uses
// (experiments/sweep_spec.hpp, whose sweep_cell makes each evaluation's settings):
//   {"data": "human_duration.csv", "fit": ["duration_ms"], "planner": "narx",
//    "free": {"beta": [0.002, 0.02], "window": [2, 10]}, "fixed": {"weights.energy": 0.05}}
// The whole spec is checked before any work: names, bounds (each free parameter at both its bounds is a cell the
// plant and planner accept), the data's columns and every row's start and goal against the plant's range.
#pragma once

#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "eyeplant/experiments/sweep_spec.hpp"

namespace eyeplant {

// The measures a fit compares, per saccade (analysis/saccade_measures.hpp: 10 % of the peak speed).
inline constexpr std::array<const char*, 3> kFitColumns = {"duration_ms", "peak_velocity_deg_s", "time_to_peak_ms"};
inline constexpr int kFitColumnCount = static_cast<int>(kFitColumns.size());
using FitMeasures = std::array<double, kFitColumnCount>;  // NaN: not measured (an empty cell) or not predicted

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

struct FitSpec {
  nlohmann::json source;             // the spec as given (with the data file made absolute)
  std::string data_file, data_hash;  // the hash of the data's bytes
  std::vector<FitRow> rows;          // every column read; the fit's objective reads only `fitted`
  std::vector<int> fitted;           // indices into kFitColumns
  std::string planner;
  nlohmann::json fixed = nlohmann::json::object();
  std::vector<FitParameter> free;  // in the spec's order
  int max_evaluations =
      300;                // of the optimizer (the intervals' profiles come on top); 1: the start's predictions alone
  bool intervals = true;  // the 95 % profile intervals
  double xtol = 1e-4;     // relative to each parameter's range
};

// Throws std::invalid_argument with a sentence for anything that would fail later.
FitSpec parse_fit_spec(const nlohmann::json& spec, const std::filesystem::path& base_dir = {});
// The data file is found relative to the spec's folder.
FitSpec load_fit_spec(const std::string& path);

// The free parameters' values as a sweep cell's parameters (whole ones as whole numbers).
nlohmann::json fit_parameters(const FitSpec& spec, std::span<const double> values);
// The settings of one evaluation: the fixed parameters, then the free ones at `values`.
SweepCell fit_cell(const FitSpec& spec, std::span<const double> values);
// One request per data row, from its start to start + amplitude along its direction, with the cell's settings.
std::vector<PlanRequest> fit_requests(const FitSpec& spec, const SweepCell& cell);

}  // namespace eyeplant
