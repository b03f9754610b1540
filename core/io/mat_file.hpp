// results.mat for MATLAB and GNU Octave users (libmatio, MAT 5): every number or text of an analysis summary as a
// variable named by its path (e.g. main_sequence_duration_ms_f, provenance_plant_hash), arrays of numbers as row
// vectors, and a table as a struct of named column vectors (results.mat's saccade_table.duration_ms).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace eyeplant {

// Named columns of equal length.
using MatColumns = std::vector<std::pair<std::string, std::vector<double>>>;

// Writes `summary` flattened and, when `columns` is not empty, the struct `table_name` of them, whole or not at all
// (read back before it is renamed into place); throws WriteError (common/atomic_file.hpp) when it cannot.
void write_mat(const std::string& path, const nlohmann::json& summary, const MatColumns& columns = {},
               const std::string& table_name = "saccade_table");

}  // namespace eyeplant
