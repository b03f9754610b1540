#include "eyeplant/io/mat_file.hpp"

#include <matio.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <limits>
#include <stdexcept>

#include "eyeplant/common/atomic_file.hpp"

namespace eyeplant {

namespace {
matvar_t* number_var(const char* name, const std::vector<double>& data, std::size_t rows, std::size_t cols) {
  std::size_t dims[2] = {rows, cols};
  // matio copies the data (no MAT_F_DONT_COPY_DATA)
  return Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, const_cast<double*>(data.data()), 0);
}

// The variables written so far; matio reports success for a variable cut short by a full disk, so the file is read
// back and counted before it is renamed into place (whole_mat).
thread_local std::size_t g_written = 0;

void write(mat_t* mat, matvar_t* v, const std::string& name) {
  const bool ok = v && Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE) == 0;
  if (v) Mat_VarFree(v);
  if (!ok) throw std::runtime_error("cannot write the MATLAB variable " + name);
  ++g_written;
}

bool whole_mat(const std::filesystem::path& path, std::size_t variables) {
  mat_t* mat = Mat_Open(path.c_str(), MAT_ACC_RDONLY);
  if (!mat) return false;
  std::size_t read = 0;
  while (matvar_t* v = Mat_VarReadNext(mat)) {
    ++read;
    Mat_VarFree(v);
  }
  Mat_Close(mat);
  return read == variables;
}

std::string mat_name(std::string name) {
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name.substr(0, 63);
}

void flatten(mat_t* mat, const std::string& name, const nlohmann::json& j) {
  if (j.is_number() || j.is_boolean()) {
    write(mat, number_var(name.c_str(), {j.is_boolean() ? (j.get<bool>() ? 1.0 : 0.0) : j.get<double>()}, 1, 1), name);
  } else if (j.is_null()) {  // a figure with no value (a fit with no saturation): NaN, as sweep.mat's missing figures
    write(mat, number_var(name.c_str(), {std::numeric_limits<double>::quiet_NaN()}, 1, 1), name);
  } else if (j.is_string()) {
    std::string text = j.get<std::string>();
    std::size_t dims[2] = {1, text.size()};
    write(mat, Mat_VarCreate(name.c_str(), MAT_C_CHAR, MAT_T_UINT8, 2, dims, text.data(), 0), name);
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      flatten(mat, mat_name(name.empty() ? it.key() : name + "_" + it.key()), it.value());
  } else if (j.is_array() && !j.empty() &&
             std::all_of(j.begin(), j.end(), [](const auto& x) { return x.is_number(); })) {
    std::vector<double> v;
    for (const auto& x : j) v.push_back(x.get<double>());
    write(mat, number_var(name.c_str(), v, 1, v.size()), name);
  }  // arrays of objects (the comparison table) stay in summary.json
}

void write_table(mat_t* mat, const std::string& name, const MatColumns& columns) {
  std::vector<std::string> names;
  for (const auto& [n, c] : columns) names.push_back(mat_name(n));
  std::vector<const char*> fields;
  for (const auto& n : names) fields.push_back(n.c_str());
  std::size_t dims[2] = {1, 1};
  matvar_t* table = Mat_VarCreateStruct(name.c_str(), 2, dims, fields.data(), static_cast<unsigned>(fields.size()));
  if (!table) throw std::runtime_error("cannot create the MATLAB struct " + name);
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const auto& col = columns[i].second;
    if (col.size() != columns.front().second.size()) {
      Mat_VarFree(table);
      throw std::runtime_error("the columns of " + name + " differ in length");
    }
    Mat_VarSetStructFieldByName(table, fields[i], 0, number_var(nullptr, col, col.size(), 1));  // the struct owns it
  }
  write(mat, table, name);
}
}  // namespace

void write_mat(const std::string& path, const nlohmann::json& summary, const MatColumns& columns,
               const std::string& table_name) {
  write_file_atomically_by(path, [&](const std::filesystem::path& tmp) {
    mat_t* mat = Mat_CreateVer(tmp.c_str(), "eyeplant results", MAT_FT_MAT5);
    if (!mat) throw WriteError(path, errno);
    g_written = 0;
    try {
      flatten(mat, "", summary);
      if (!columns.empty()) write_table(mat, table_name, columns);
    } catch (...) {
      Mat_Close(mat);
      throw;
    }
    Mat_Close(mat);
    return whole_mat(tmp, g_written);
  });
}

}  // namespace eyeplant
