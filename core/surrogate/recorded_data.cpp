#include "eyeplant/surrogate/recorded_data.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "eyeplant/common/csv_cells.hpp"

namespace eyeplant {

namespace {
struct Row {
  double t_ms = std::nan("");
  Vec6 x = Vec6::Zero(), u = Vec6::Zero();
  bool ok = false;
};
}  // namespace

TrainingData training_data_from_recording(const std::string& path, int step_ms, int min_episode_ms,
                                          RecordedDataReport* report) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read the recording '" + path + "'");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = csv_header(line);
  auto col = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    throw std::runtime_error("the recording '" + path + "' has no column " + name +
                             " (is it the CSV of `eyeplant bridge --record`?)");
  };
  const int t = col("robot_t_ms"), rx = col("r_x"), wx = col("w_x"), m0 = col("motor_IR");
  RecordedDataReport rep;
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    ++rep.rows;
    const auto cells = split_csv_line(line);
    Row r;
    auto num = [&](int i, double& out) {
      if (i >= static_cast<int>(cells.size()) || cells[i].empty()) return false;
      const auto v = csv_number(cells[i]);
      if (v) out = *v;
      return v.has_value();
    };
    r.ok = num(t, r.t_ms);
    for (int k = 0; k < 3; ++k) r.ok = r.ok && num(rx + k, r.x(k)) && num(wx + k, r.x(3 + k));
    for (int k = 0; k < 6; ++k) r.ok = r.ok && num(m0 + k, r.u(k));
    rep.states += r.ok;
    rows.push_back(r);
  }

  // contiguous runs of states one robot period apart
  TrainingData data;
  const int min_steps = std::max(2, min_episode_ms / step_ms);
  std::size_t a = 0;
  while (a < rows.size()) {
    while (a < rows.size() && !rows[a].ok) ++a;
    std::size_t b = a;
    while (b + 1 < rows.size() && rows[b + 1].ok && std::abs(rows[b + 1].t_ms - rows[b].t_ms - 1.0) < 1e-6) ++b;
    if (b + 1 < rows.size()) ++rep.gaps;
    if (a < rows.size()) {
      // row i is the state at the end of period i, after motor angles u_i; a step from row i holds rows i+1..i+step
      Sequence s;
      for (std::size_t i = a; i + static_cast<std::size_t>(step_ms) <= b; i += static_cast<std::size_t>(step_ms)) {
        s.x.push_back(rows[i].x);
        Vec6 u = Vec6::Zero();
        for (int k = 1; k <= step_ms; ++k) u += rows[i + static_cast<std::size_t>(k)].u;
        s.u.push_back(u / step_ms);
      }
      if (!s.u.empty()) s.x.push_back(rows[a + s.u.size() * static_cast<std::size_t>(step_ms)].x);
      if (s.steps() >= min_steps) {
        rep.kept_ms += s.steps() * step_ms;
        data.episodes.push_back(std::move(s));
      }
    }
    a = b + 1;
  }
  rep.episodes = static_cast<int>(data.episodes.size());
  data.kept_ms = rep.kept_ms;
  if (report) *report = rep;
  if (data.episodes.empty())
    throw std::runtime_error("the recording '" + path + "' holds no run of states of " +
                             std::to_string(min_episode_ms) + " ms or more to train on (" + std::to_string(rep.states) +
                             " states in " + std::to_string(rep.rows) + " rows)");
  return data;
}

}  // namespace eyeplant
