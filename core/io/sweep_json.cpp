#include "eyeplant/io/sweep_json.hpp"

#include <cctype>
#include <cmath>

#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/common/version.hpp"
#include "eyeplant/io/experiment_json.hpp"
#include "eyeplant/io/mat_file.hpp"

namespace eyeplant {

using nlohmann::json;

double SweepRow::figure(const std::string& name) const {
  double out = NAN;
  for (const auto& [n, v] : figures)
    if (n == name) out = v;
  return out;
}

std::string column_name(const std::string& s) {
  std::string c;
  for (const char ch : s)
    if (std::isalnum(static_cast<unsigned char>(ch)))
      c += ch;
    else if (!c.empty() && c.back() != '_')
      c += '_';
  while (!c.empty() && c.back() == '_') c.pop_back();
  return c;
}

namespace {
double as_number(const json& v) {
  if (v.is_number()) return v.get<double>();
  if (v.is_boolean()) return v.get<bool>() ? 1.0 : 0.0;
  if (v.is_array() && !v.empty()) return as_number(v[0]);
  return NAN;
}

std::string as_text(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

json sweep_json(const SweepSpec& spec, const std::vector<SweepRow>& rows) {
  json cells = json::array();
  for (const SweepRow& r : rows) {
    json row = {{"cell", r.cell.id}, {"params", r.cell.params}};
    if (!r.figures.empty()) row["figures"] = headlines_json(r.figures);
    cells.push_back(row);
  }
  return {{"version", kVersion}, {"isa", kIsa}, {"spec", spec.source}, {"swept", spec.swept}, {"cells", cells}};
}

void write_sweep_csv(const std::filesystem::path& file, const SweepSpec& spec, const std::vector<SweepRow>& rows,
                     const std::vector<std::string>& headline_names) {
  write_file_atomically(file, [&](std::ostream& out) {
    out << "cell";
    for (const std::string& p : spec.swept) out << "," << p;
    for (const std::string& n : headline_names) out << "," << n;
    out << "\n";
    out.precision(10);
    for (const SweepRow& r : rows) {
      out << r.cell.id;
      for (const std::string& p : spec.swept) {
        const std::string t = as_text(r.cell.params.value(p, json()));
        out << "," << (t.find(',') != std::string::npos ? "\"" + t + "\"" : t);
      }
      for (const std::string& n : headline_names) {
        const double v = r.figure(n);
        out << ",";
        if (std::isfinite(v)) out << v;
      }
      out << "\n";
    }
  });
}

// sweep.mat: one row vector per column (the parameters as numbers)
void write_sweep_mat(const std::filesystem::path& file, const SweepSpec& spec, const std::vector<SweepRow>& rows,
                     const std::vector<std::string>& headline_names) {
  json columns = json::object();
  for (const std::string& p : spec.swept) {
    json col = json::array();
    for (const SweepRow& r : rows) col.push_back(param_number(r.cell, p));
    columns[column_name(p)] = col;
  }
  for (const std::string& n : headline_names) {
    json col = json::array();
    for (const SweepRow& r : rows) col.push_back(r.figure(n));
    columns[n] = col;
  }
  write_mat(file.string(), columns);
}
}  // namespace

double param_number(const SweepCell& cell, const std::string& parameter) {
  return as_number(cell.params.value(parameter, json()));
}

void write_sweep_tables(const std::filesystem::path& dir, const SweepSpec& spec, const std::vector<SweepRow>& rows,
                        const std::vector<std::string>& headline_names) {
  write_file_atomically(dir / "sweep.json", sweep_json(spec, rows).dump(2) + "\n");
  write_sweep_csv(dir / "sweep.csv", spec, rows, headline_names);
  write_sweep_mat(dir / "sweep.mat", spec, rows, headline_names);
}

}  // namespace eyeplant
