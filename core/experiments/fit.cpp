#include "eyeplant/experiments/fit.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>

#include "eyeplant/analysis/saccade_measures.hpp"
#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/common/rotation.hpp"
#include "eyeplant/io/fit_json.hpp"

namespace eyeplant {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

FitPrediction predicted(const Saccade& s) {
  FitPrediction p;
  p.predicted.fill(kNaN);
  p.amplitude_deg = kNaN;
  if (!s.ok()) {
    p.status = to_string(s.status);
    return p;
  }
  const std::vector<Sample>& x = s.execution.trajectory.samples;
  if (x.size() < 3) {
    p.status = "no run to measure";
    return p;
  }
  const SaccadeMeasures m = measure_saccade(x);
  // the whole movement, from the start to where the run ends
  p.amplitude_deg = std::hypot(azimuth_deg(x.back().r) - azimuth_deg(x.front().r),
                               elevation_deg(x.back().r) - elevation_deg(x.front().r));
  if (m.amplitude_deg < kOneMovementShare * p.amplitude_deg) {
    std::ostringstream why;
    why.precision(3);
    why << "not one movement: the speed fell below 10 % of its peak after " << m.amplitude_deg << " of "
        << p.amplitude_deg << " deg";
    p.status = why.str();
    return p;
  }
  p.predicted = {m.duration_ms, m.peak_velocity_deg_s, m.time_to_peak_ms};
  return p;
}

std::string values_text(const FitSpec& s, std::span<const double> x) {
  std::ostringstream o;
  o.precision(6);
  for (std::size_t k = 0; k < x.size(); ++k)
    o << (k ? " " : "") << s.free[k].name << "=" << (s.free[k].whole ? std::round(x[k]) : x[k]);
  return o.str();
}
}  // namespace

double fit_objective(const FitSpec& s, const std::vector<FitPrediction>& rows, std::vector<double>* residuals) {
  double total = 0.0;
  for (int c : s.fitted) {
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < s.rows.size(); ++i) {
      const double m = s.rows[i].measured[c];
      if (!std::isfinite(m)) continue;
      const double p = rows[i].predicted[c];
      const double r = std::isfinite(p) ? (p - m) / m : kFailedSaccadeError;
      sum += r * r;
      ++n;
      if (residuals) residuals->push_back(r);
    }
    total += sum / n;
  }
  return total;
}

// ---- the evaluations and their file

FitEvaluations::FitEvaluations(std::filesystem::path file, const FitSpec& spec, FitService service, Say say)
    : file_(std::move(file)), spec_(spec), service_(std::move(service)), say_(std::move(say)) {
  std::ifstream in(file_);
  for (std::string line; std::getline(in, line);)
    if (std::optional<HeldEvaluation> e = parse_evaluation_line(line, spec_.rows.size())) {
      loaded_.insert(e->key);
      held_[e->key] = std::move(e->rows);
    }
  held_at_start_ = held_.size();
  std::ifstream tail(file_, std::ios::binary | std::ios::ate);
  if (tail && tail.tellg() > 0) {
    tail.seekg(-1, std::ios::end);
    ends_mid_line_ = tail.get() != '\n';
  }
  if (held_at_start_ > 0)
    say_(std::to_string(held_at_start_) + " evaluation(s) kept in " + file_.string() + " to reuse");
}

const std::vector<FitPrediction>& FitEvaluations::at(std::span<const double> x) {
  const std::string k = evaluation_key(spec_, x);
  if (auto it = held_.find(k); it != held_.end()) {
    reused_ += loaded_.erase(k);  // an earlier run's, counted once
    return it->second;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const SweepCell cell = fit_cell(spec_, x);
  std::vector<PlanRequest> requests = fit_requests(spec_, cell);
  for (std::size_t i = 0; i < requests.size(); ++i) requests[i].execution.noise_seed = i + 1;  // each row its own draw
  std::vector<FitPrediction> rows(requests.size());
  std::set<std::string> sources;
  std::size_t answered = 0;
  service_(cell, requests, [&](std::size_t i, Saccade s, const std::string& source) {
    rows[i] = predicted(s);
    sources.insert(source);
    ++answered;
  });
  if (answered != requests.size())
    throw std::runtime_error("an evaluation was answered for " + std::to_string(answered) + " of " +
                             std::to_string(requests.size()) + " saccades");
  const std::string text = (ends_mid_line_ ? "\n" : "") + evaluation_line(k, spec_, x, sources, rows);
  // one write of the whole line, appended: a kill leaves the file's earlier lines whole
  // (a line cut short by a full disk is skipped when the file is read again, and the next starts on its own line)
  const int fd = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw WriteError(file_, errno);
  const ssize_t wrote = ::write(fd, text.data(), text.size());
  const int error = wrote < 0 ? errno : ENOSPC;  // a short write: the disk filled
  ::close(fd);
  if (wrote != static_cast<ssize_t>(text.size())) throw WriteError(file_, error);
  ends_mid_line_ = false;
  ++computed_;
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return held_[k] = std::move(rows);
}

double FitEvaluations::objective(std::span<const double> x) {
  const std::size_t before = computed_;
  const double j = fit_objective(spec_, at(x));
  ++calls_;
  history_.emplace_back(std::vector<double>(x.begin(), x.end()), j);
  if (calls_ == 1 || j < best_) best_ = j;
  std::ostringstream o;
  o.precision(4);
  o << "fit: evaluation " << calls_;
  if (expected_ > 0) o << " of at most " << expected_;
  o << ": objective " << j << " (best " << best_ << ") at " << values_text(spec_, x);
  if (computed_ == before) {
    o << " (kept)";
  } else if (expected_ > calls_) {
    const double each = seconds_ / static_cast<double>(computed_);
    o << "; " << std::setprecision(2) << each << " s each, at most about "
      << static_cast<long long>(each * static_cast<double>(expected_ - calls_)) << " s left";
  }
  say_(o.str());
  return j;
}

}  // namespace eyeplant
