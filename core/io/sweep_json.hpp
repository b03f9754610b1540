// What a sweep writes of its table (core/experiments/sweep_results.hpp): DIR/sweep.json (the spec, the swept
// parameters, every cell's parameters and headlines), sweep.csv (one row per cell: its swept parameters as given, its
// headlines) and sweep.mat (one row vector per column, the parameters as numbers, NaN where a figure is absent).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "eyeplant/analysis/experiment_results.hpp"
#include "eyeplant/io/sweep_spec_json.hpp"

namespace eyeplant {

// One cell's row: its headlines (NaN where a figure is absent, or the cell has none of that name).
struct SweepRow {
  const SweepCell& cell;
  Headlines figures;
  double figure(const std::string& name) const;  // the last of that name, as sweep.json's object keeps it
};

// A property as a column (CSV, MAT variable): each run of other characters one '_', none at the ends, so that
// "accuracy slope (azimuth, eq. 6)" is accuracy_slope_azimuth_eq_6.
std::string column_name(const std::string& property);

// A swept parameter's value in `cell` as a number for the table and the figures (booleans as 0/1, lists by their
// first entry, NaN otherwise).
double param_number(const SweepCell& cell, const std::string& parameter);

// DIR/sweep.json, sweep.csv and sweep.mat of `rows` (the spec's cells in order), `headline_names` their columns.
void write_sweep_tables(const std::filesystem::path& dir, const SweepSpec& spec, const std::vector<SweepRow>& rows,
                        const std::vector<std::string>& headline_names);

}  // namespace eyeplant
