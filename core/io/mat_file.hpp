// results.mat for MATLAB users (libmatio, MAT 5): every number of an analysis summary as a variable named by
// its path (e.g. main_sequence_duration_ms_f), arrays of numbers as row vectors, and the per-saccade table
// (saccade_table, its column names in saccade_columns).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace eyeplant {

// `columns` names the columns of `table` (one row per saccade); throws std::runtime_error on a write error.
void write_mat(const std::string& path, const nlohmann::json& summary, const std::vector<std::string>& columns,
               const std::vector<std::vector<double>>& table);

}  // namespace eyeplant
