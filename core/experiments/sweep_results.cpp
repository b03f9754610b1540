#include "eyeplant/experiments/sweep_results.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "eyeplant/io/saccade_table.hpp"
#include "eyeplant/io/summary_file.hpp"
#include "eyeplant/io/sweep_json.hpp"
#include "eyeplant/report/sweep_figures.hpp"

namespace eyeplant {

namespace {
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

std::size_t write_sweep_results(const std::filesystem::path& dir, const SweepSpec& spec) {
  std::vector<SweepRow> rows;
  std::vector<std::string> headline_names;
  for (const SweepCell& c : spec.cells) {
    rows.push_back({c, cell_headlines(dir / "cells" / c.id)});
    if (headline_names.empty())
      for (const auto& [name, v] : rows.back().figures) headline_names.push_back(name);
  }
  write_sweep_tables(dir, spec, rows, headline_names);
  std::vector<SweepFigureCell> figure_cells;
  for (const SweepRow& r : rows) {
    SweepFigureCell f;
    for (const std::string& p : spec.swept) f.params.push_back(param_number(r.cell, p));
    for (const std::string& n : headline_names) f.figures.push_back(r.figure(n));
    figure_cells.push_back(f);
  }
  if (!spec.cells.empty())
    write_sweep_figures(dir / "figures", spec.swept,
                        headline_titles(dir / "cells" / spec.cells.front().id, headline_names), figure_cells);
  return rows.size();
}

}  // namespace eyeplant
