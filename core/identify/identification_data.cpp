#include "eyeplant/identify/identification_data.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string_view>

#include "eyeplant/common/csv_cells.hpp"

namespace eyeplant {

std::size_t IdentificationData::periods() const {
  std::size_t n = 0;
  for (const IdentificationEpisode& e : episodes) n += e.periods();
  return n;
}

namespace {
const char* const kMotors[kCables] = {"IR", "MR", "SR", "LR", "IO", "SO"};

struct Columns {
  int t = -1, r = -1, w = -1, u[kCables] = {-1, -1, -1, -1, -1, -1};
};

Columns columns(const std::vector<std::string>& header, const std::string& path) {
  auto col = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    throw std::runtime_error("the recording '" + path + "' has no column " + name +
                             " (is it the CSV of `eyeplant bridge --record`?)");
  };
  Columns c;
  c.t = col("robot_t_ms");
  c.r = col("r_x");
  c.w = col("w_x");
  for (int m = 0; m < kCables; ++m) c.u[m] = col(std::string("out_u_") + kMotors[m]);
  return c;
}

// One row: its robot time, state and command, or false when it lacks one of them.
bool parse_row(const std::vector<std::string_view>& cells, const Columns& c, double& t, Vec3& r, Vec3& w, Vec6& u) {
  auto num = [&](int i, double& out) {
    if (i >= static_cast<int>(cells.size()) || cells[static_cast<std::size_t>(i)].empty()) return false;
    const auto v = csv_number(cells[static_cast<std::size_t>(i)]);
    if (v) out = *v;
    return v.has_value();
  };
  bool ok = num(c.t, t);
  for (int k = 0; k < 3; ++k) ok = ok && num(c.r + k, r(k)) && num(c.w + k, w(k));
  for (int m = 0; m < kCables; ++m) ok = ok && num(c.u[m], u(m));
  return ok;
}
}  // namespace

IdentificationData identification_data_from_recording(const std::string& path, double min_episode_ms) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read the recording '" + path + "'");
  std::string line;
  std::getline(in, line);
  const Columns c = columns(csv_header(line), path);
  IdentificationData data;
  IdentificationEpisode run;
  double last_t = std::nan("");
  auto close_run = [&] {
    if (static_cast<double>(run.periods()) * 1e3 * data.sample_time >= min_episode_ms)
      data.episodes.push_back(std::move(run));
    run = {};
  };
  while (std::getline(in, line)) {
    double t = 0.0;
    Vec3 r, w;
    Vec6 u;
    if (!parse_row(split_csv_line(line), c, t, r, w, u)) {
      close_run();
      continue;
    }
    if (!run.r.empty() && std::abs(t - last_t - 1e3 * data.sample_time) > 1e-6) close_run();
    run.command.push_back(u);
    run.r.push_back(r);
    run.omega.push_back(w);
    last_t = t;
  }
  close_run();
  return data;
}

HeldOutSplit split_held_out(const IdentificationData& d, double held_out) {
  if (!(held_out >= 0.0 && held_out <= 0.9)) throw std::invalid_argument("the held-out fraction must be 0..0.9");
  HeldOutSplit s;
  s.fit.sample_time = s.check.sample_time = d.sample_time;
  for (const IdentificationEpisode& e : d.episodes) {
    const std::size_t n = e.periods();
    const auto cut = n - static_cast<std::size_t>(std::lround(held_out * static_cast<double>(n)));
    auto part = [&](std::size_t a, std::size_t b) {  // samples a..b
      IdentificationEpisode p;
      p.command.assign(e.command.begin() + static_cast<std::ptrdiff_t>(a),
                       e.command.begin() + static_cast<std::ptrdiff_t>(b + 1));
      p.r.assign(e.r.begin() + static_cast<std::ptrdiff_t>(a), e.r.begin() + static_cast<std::ptrdiff_t>(b + 1));
      p.omega.assign(e.omega.begin() + static_cast<std::ptrdiff_t>(a),
                     e.omega.begin() + static_cast<std::ptrdiff_t>(b + 1));
      return p;
    };
    if (cut > 0) s.fit.episodes.push_back(part(0, cut));
    if (cut < n) s.check.episodes.push_back(part(cut, n));
  }
  return s;
}

std::string identification_data_violation(const IdentificationData& d, const MotorRange& range, double min_ms) {
  char buf[256];
  const double ms = static_cast<double>(d.periods()) * 1e3 * d.sample_time;
  if (d.episodes.empty() || ms < min_ms) {
    std::snprintf(buf, sizeof buf,
                  "the recording is too short to identify the plant: %.0f ms of contiguous measured states, at least "
                  "%.0f ms are needed",
                  ms, min_ms);
    return buf;
  }
  std::size_t at_bound[kCables] = {};
  for (const IdentificationEpisode& e : d.episodes) {
    for (std::size_t i = 0; i < e.r.size(); ++i) {
      if (!e.r[i].allFinite() || !e.omega[i].allFinite() || !e.command[i].allFinite())
        return "the recording holds a non-finite state or command; it cannot be fitted";
      for (int m = 0; m < kCables; ++m)
        at_bound[m] += e.command[i](m) <= range.u_min + 1e-9 || e.command[i](m) >= range.u_max - 1e-9;
    }
  }
  const std::size_t n = d.periods() + d.episodes.size();
  for (int m = 0; m < kCables; ++m)
    if (static_cast<double>(at_bound[m]) > 0.01 * static_cast<double>(n)) {
      std::snprintf(buf, sizeof buf,
                    "motor %s is saturated: its command is at the motor range's bound (%.3g or %.3g rad) in %zu of "
                    "%zu periods, so the plant did not get the motion the fit would assume; record an excitation "
                    "inside the range",
                    kMotors[m], range.u_min, range.u_max, at_bound[m], n);
      return buf;
    }
  return {};
}

}  // namespace eyeplant
