#include "io/mat_file.hpp"

#include <matio.h>

#include <stdexcept>

namespace eyeplant {

namespace {
void write_var(mat_t* mat, const std::string& name, std::vector<double> data, std::size_t rows, std::size_t cols) {
  std::size_t dims[2] = {rows, cols};
  matvar_t* v = Mat_VarCreate(name.substr(0, 63).c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, data.data(), 0);
  if (!v || Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE) != 0) {
    if (v) Mat_VarFree(v);
    throw std::runtime_error("cannot write the MATLAB variable " + name);
  }
  Mat_VarFree(v);
}

void flatten(mat_t* mat, const std::string& name, const nlohmann::json& j) {
  if (j.is_number()) {
    write_var(mat, name, {j.get<double>()}, 1, 1);
  } else if (j.is_boolean()) {
    write_var(mat, name, {j.get<bool>() ? 1.0 : 0.0}, 1, 1);
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      std::string key = it.key();
      for (char& c : key)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      flatten(mat, name.empty() ? key : name + "_" + key, it.value());
    }
  } else if (j.is_array() && !j.empty() && std::all_of(j.begin(), j.end(), [](const auto& x) { return x.is_number(); })) {
    std::vector<double> v;
    for (const auto& x : j) v.push_back(x.get<double>());
    write_var(mat, name, v, 1, v.size());
  }  // strings and arrays of objects (the comparison table) stay in summary.json
}
}  // namespace

void write_mat(const std::string& path, const nlohmann::json& summary, const std::vector<std::string>& columns,
               const std::vector<std::vector<double>>& table) {
  mat_t* mat = Mat_CreateVer(path.c_str(), "eyeplant results", MAT_FT_MAT5);
  if (!mat) throw std::runtime_error("cannot create '" + path + "'");
  try {
    flatten(mat, "", summary);
    if (!table.empty()) {
      const std::size_t rows = table.size(), cols = table.front().size();
      std::vector<double> data(rows * cols);  // MATLAB is column-major
      for (std::size_t r = 0; r < rows; ++r)
        for (std::size_t c = 0; c < cols; ++c) data[c * rows + r] = table[r][c];
      write_var(mat, "saccade_table", data, rows, cols);  // "saccades" is the count, from the summary
    }
    std::string names;
    for (const auto& c : columns) names += (names.empty() ? "" : ",") + c;
    std::size_t dims[2] = {1, names.size()};
    matvar_t* v = Mat_VarCreate("saccade_columns", MAT_C_CHAR, MAT_T_UINT8, 2, dims, names.data(), 0);
    if (v) {
      Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE);
      Mat_VarFree(v);
    }
  } catch (...) {
    Mat_Close(mat);
    throw;
  }
  Mat_Close(mat);
}

}  // namespace eyeplant
