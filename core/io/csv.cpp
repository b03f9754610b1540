#include "eyeplant/io/csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string_view>

#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/common/csv_cells.hpp"

namespace eyeplant {

namespace {
// One row of a trajectory file, built in place and written with one call: std::to_chars prints the shortest
// text that reads back as the same double, without printf's multi-precision arithmetic (a batch client writes
// every trajectory it receives, and this used to be most of its time), so that a resumed run reads back exactly
// what it computed.
class RowWriter {
 public:
  void number(double v) {
    if (p_ != buf_) *p_++ = ',';
    p_ = std::to_chars(p_, end_, v).ptr;
  }
  void text(std::string_view t) {
    const std::size_t n = std::min<std::size_t>(t.size(), static_cast<std::size_t>(end_ - p_));
    p_ = std::copy_n(t.data(), n, p_);
  }
  void end_line(std::string& out) {
    *p_++ = '\n';
    out.append(buf_, static_cast<std::size_t>(p_ - buf_));
    p_ = buf_;
  }

 private:
  char buf_[1024];  // 26 cells of at most 24 characters each
  char* p_ = buf_;
  char* const end_ = buf_ + sizeof buf_ - 1;
};

const std::array<std::string, 3> kHeadTorqueColumns = {"tau_hx", "tau_hy", "tau_hz"};
}  // namespace

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read '" + path + "'");
  CsvTable t;
  std::string line;
  if (!std::getline(in, line)) throw std::invalid_argument("'" + path + "' is empty: a header line is expected");
  t.header = csv_header(line);
  for (std::size_t c = 0; c < t.header.size(); ++c)  // which of two columns of one name is meant: neither
    if (std::find(t.header.begin(), t.header.begin() + static_cast<std::ptrdiff_t>(c), t.header[c]) !=
        t.header.begin() + static_cast<std::ptrdiff_t>(c))
      throw std::invalid_argument("'" + path + "': the header names the column '" + t.header[c] + "' twice");
  for (std::size_t line_no = 2; std::getline(in, line); ++line_no) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto cells = split_csv_line(line);
    if (cells.size() != t.header.size())
      throw std::invalid_argument("'" + path + "' line " + std::to_string(line_no) + ": " +
                                  std::to_string(cells.size()) + " values, but the header names " +
                                  std::to_string(t.header.size()) + " columns");
    std::vector<double> row(cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const auto v = csv_number(cells[c]);
      if (!v)
        throw std::invalid_argument("'" + path + "' line " + std::to_string(line_no) + ", column '" + t.header[c] +
                                    "': '" + std::string(cells[c]) + "' is not a finite number");
      row[c] = *v;
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

CommandSequence read_commands_csv(const std::string& path, bool with_head, double sample_ms) {
  const CsvTable t = read_csv(path);
  std::vector<std::string> need = {"t_ms"};
  for (auto n : kCableNames) need.push_back("u_" + std::string(n));
  if (with_head) need.insert(need.end(), kHeadTorqueColumns.begin(), kHeadTorqueColumns.end());
  std::vector<int> col;
  for (const auto& n : need) {
    const int c = t.column(n);
    if (c < 0)
      throw std::invalid_argument("'" + path + "' has no column '" + n + "' (the header must hold " + [&] {
        std::string all;
        for (const auto& x : need) all += (all.empty() ? "" : ",") + x;
        return all;
      }() + ")");
    col.push_back(c);
  }
  if (!with_head && t.column("tau_hx") >= 0)
    throw std::invalid_argument(
        "'" + path + "' gives head torques, but the plant has no head (set head.enabled in the configuration)");
  if (t.rows.empty()) throw std::invalid_argument("'" + path + "' holds no commands");

  CommandSequence seq;
  seq.t0_ms = t.rows.front()[col[0]];
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    const auto& row = t.rows[k];
    if (k > 0) {
      const double step = row[col[0]] - t.rows[k - 1][col[0]];
      if (std::abs(step - sample_ms) > 1e-6 * sample_ms)
        throw std::invalid_argument("'" + path + "' line " + std::to_string(k + 2) + ": t_ms goes from " +
                                    std::to_string(t.rows[k - 1][col[0]]) + " to " + std::to_string(row[col[0]]) +
                                    "; each row must follow the last by one sample (" + std::to_string(sample_ms) +
                                    " ms)");
    }
    Vec6 u;
    for (int m = 0; m < kCables; ++m) u(m) = row[col[1 + m]];
    seq.u.push_back(u);
    if (with_head) seq.tau_head.emplace_back(row[col[7]], row[col[8]], row[col[9]]);
  }
  return seq;
}

TrajectoryFile read_trajectory_csv(const std::string& path) {
  const CsvTable t = read_csv(path);
  auto columns = [&](const std::string& prefix, const auto& names, bool needed) {
    std::vector<int> col;
    for (auto n : names) col.push_back(t.column(prefix + std::string(n)));
    const bool all = std::find(col.begin(), col.end(), -1) == col.end();
    if (!all && needed)
      throw std::invalid_argument("'" + path +
                                  "' is not a trajectory: it needs the columns t_ms,r_x,r_y,r_z,w_x,w_y,w_z (as "
                                  "`eyeplant simulate --out` writes)");
    if (!all) col.clear();
    return col;
  };
  static constexpr std::array<std::string_view, 3> xyz = {"x", "y", "z"};
  const std::vector<int> time = columns("t_", std::array<std::string_view, 1>{"ms"}, true),
                         r = columns("r_", xyz, true), w = columns("w_", xyz, true),
                         tension = columns("T_", kCableNames, false), head = columns("h_", xyz, false),
                         u = columns("u_", kCableNames, false);
  const int slack = t.column("slack");
  if (t.rows.empty()) throw std::invalid_argument("'" + path + "' holds no samples");
  TrajectoryFile f;
  f.has_tensions = !tension.empty();
  for (const auto& row : t.rows) {
    Sample s;
    s.t_ms = row[time[0]];
    for (int i = 0; i < 3; ++i) {
      s.r(i) = row[r[i]];
      s.omega(i) = row[w[i]];
      if (!head.empty()) s.head_r(i) = row[head[i]];
    }
    for (int m = 0; m < kCables && f.has_tensions; ++m) {
      s.tension(m) = row[tension[m]];
      if (s.tension(m) <= 0.0) s.slack_mask = static_cast<std::uint8_t>(s.slack_mask | (1u << m));
    }
    if (slack >= 0 && row[slack] == 0.0) s.slack_mask = 0;  // the flag rules (a robot may report no tensions)
    if (slack >= 0 && row[slack] != 0.0 && s.slack_mask == 0) s.slack_mask = 0x3f;  // slack, cable unknown
    f.samples.push_back(s);
    if (!u.empty()) {
      Vec6 c;
      for (int m = 0; m < kCables; ++m) c(m) = row[u[m]];
      f.commands.push_back(c);
    }
  }
  return f;
}

void write_trajectory_csv(const std::string& path, const Trajectory& traj, double t0_ms, bool with_head,
                          std::span<const Vec6> commands, bool tensions) {
  std::string out = "t_ms,r_x,r_y,r_z,w_x,w_y,w_z";
  for (auto n : kCableNames) out += ",T_" + std::string(n);
  out += ",slack";
  if (with_head) out += ",h_x,h_y,h_z";
  if (!commands.empty())
    for (auto n : kCableNames) out += ",u_" + std::string(n);
  out += '\n';
  out.reserve(out.size() + traj.samples.size() * 200);
  RowWriter row;
  for (std::size_t k = 0; k < traj.samples.size(); ++k) {
    const Sample& s = traj.samples[k];
    row.number(t0_ms + s.t_ms);
    for (int i = 0; i < 3; ++i) row.number(s.r(i));
    for (int i = 0; i < 3; ++i) row.number(s.omega(i));
    if (tensions) {
      for (int m = 0; m < kCables; ++m) row.number(s.tension(m));
      row.text(s.slack() ? ",1" : ",0");
    } else {
      row.text(",,,,,,,");
    }
    if (with_head)
      for (int i = 0; i < 3; ++i) row.number(s.head_r(i));
    if (!commands.empty()) {
      const Vec6& u = commands[k < commands.size() ? k : commands.size() - 1];
      for (int m = 0; m < kCables; ++m) row.number(u(m));
    }
    row.end_line(out);
  }
  write_file_atomically(path, out);
}

}  // namespace eyeplant
