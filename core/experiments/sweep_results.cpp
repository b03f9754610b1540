#include "eyeplant/experiments/sweep_results.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/common/version.hpp"
#include "eyeplant/io/experiment_json.hpp"
#include "eyeplant/io/mat_file.hpp"
#include "eyeplant/io/saccade_table.hpp"
#include "eyeplant/io/summary_file.hpp"
#include "eyeplant/report/sweep_figures.hpp"

namespace eyeplant {

using nlohmann::json;

namespace {
// A property as a column (CSV, MAT variable): each run of other characters one '_', none at the ends, so that
// "accuracy slope (azimuth, eq. 6)" is accuracy_slope_azimuth_eq_6.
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

// What a cell's summary.json holds, or the sentence of a cell without one.
SummaryFile read_cell(const std::filesystem::path& dir) {
  try {
    return read_summary_file(dir / "summary.json");
  } catch (const std::runtime_error&) {
    throw std::runtime_error("the cell " + dir.string() + " has no readable summary.json");
  }
}

// The figures' titles: a comparison row's property as written (punctuation and all), else the headline's name.
std::vector<std::string> headline_titles(const std::filesystem::path& cell, const std::vector<std::string>& names) {
  std::map<std::string, std::string> property;
  const SummaryFile s = read_cell(cell);
  if (!s.planned && !s.headlines)
    for (const SeedComparison& row : s.comparison) property[column_name(row.property)] = row.property;
  std::vector<std::string> titles;
  for (const std::string& n : names) titles.push_back(property.count(n) ? property[n] : n);
  return titles;
}

double p50(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// A parameter's value as a number for the table and the figures (booleans as 0/1, lists by their first entry).
double as_number(const json& v) {
  if (v.is_number()) return v.get<double>();
  if (v.is_boolean()) return v.get<bool>() ? 1.0 : 0.0;
  if (v.is_array() && !v.empty()) return as_number(v[0]);
  return NAN;
}

std::string as_text(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }
}  // namespace

Headlines cell_headlines(const std::filesystem::path& dir) {
  const SummaryFile s = read_cell(dir);
  if (!s.planned) {  // not a paradigm: its own headlines, or its comparison's figures
    if (s.headlines) return *s.headlines;
    Headlines h;
    for (const SeedComparison& row : s.comparison)
      if (!std::isnan(row.ours)) h.emplace_back(column_name(row.property), row.ours);
    return h;
  }
  Headlines h = s.paradigm_figures;
  int settled = 0, failed = 0;
  std::vector<double> plan_ms;
  for (const SaccadeRow& r : read_saccade_table(dir)) {
    settled += r.settles;
    failed += r.status != "ok";
    plan_ms.push_back(r.plan_time_ms);
  }
  h.emplace_back("settled", settled);
  h.emplace_back("failed", failed);
  h.emplace_back("plan_time_ms_p50", p50(plan_ms));
  return h;
}

namespace {
// One cell's row: its headlines (NaN where a figure is absent, or the cell has none of that name).
struct SweepRow {
  const SweepCell& cell;
  Headlines figures;
  double figure(const std::string& name) const {  // the last of that name, as sweep.json's object keeps it
    double out = NAN;
    for (const auto& [n, v] : figures)
      if (n == name) out = v;
    return out;
  }
};

json sweep_json(const SweepSpec& spec, const std::vector<SweepRow>& rows) {
  json cells = json::array();
  for (const SweepRow& r : rows) {
    json row = {{"cell", r.cell.id}, {"params", r.cell.params}};
    if (!r.figures.empty()) row["figures"] = headlines_json(r.figures);
    cells.push_back(row);
  }
  return {{"version", kVersion}, {"isa", kIsa}, {"spec", spec.source}, {"swept", spec.swept}, {"cells", cells}};
}

double param(const SweepRow& r, const std::string& p) { return as_number(r.cell.params.value(p, json())); }
}  // namespace

std::size_t write_sweep_results(const std::filesystem::path& dir, const SweepSpec& spec) {
  std::vector<SweepRow> rows;
  std::vector<std::string> headline_names;
  for (const SweepCell& c : spec.cells) {
    rows.push_back({c, cell_headlines(dir / "cells" / c.id)});
    if (headline_names.empty())
      for (const auto& [name, v] : rows.back().figures) headline_names.push_back(name);
  }
  write_file_atomically(dir / "sweep.json", sweep_json(spec, rows).dump(2) + "\n");
  write_file_atomically(dir / "sweep.csv", [&](std::ostream& out) {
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
  // sweep.mat: one row vector per column (the parameters as numbers), cell ids in `cells`
  json columns = json::object();
  for (const std::string& p : spec.swept) {
    json col = json::array();
    for (const SweepRow& r : rows) col.push_back(param(r, p));
    columns[column_name(p)] = col;
  }
  for (const std::string& n : headline_names) {
    json col = json::array();
    for (const SweepRow& r : rows) col.push_back(r.figure(n));
    columns[n] = col;
  }
  write_mat((dir / "sweep.mat").string(), columns);
  std::vector<SweepFigureCell> figure_cells;
  for (const SweepRow& r : rows) {
    SweepFigureCell f;
    for (const std::string& p : spec.swept) f.params.push_back(param(r, p));
    for (const std::string& n : headline_names) f.figures.push_back(r.figure(n));
    figure_cells.push_back(f);
  }
  if (!spec.cells.empty())
    write_sweep_figures(dir / "figures", spec.swept,
                        headline_titles(dir / "cells" / spec.cells.front().id, headline_names), figure_cells);
  return rows.size();
}

}  // namespace eyeplant
