// `eyeplant fit`: the free parameters of a planner and plant fitted to measured saccades (docs/fit.md). Each
// evaluation plans and executes the data's saccades with one set of values (through the servers or in process, as a
// sweep's cells), measures them (10 % of the peak speed, analysis/saccade_measures.hpp) and scores them by the
// objective below. NLopt's BOBYQA (derivative-free, bounded) fits the continuous parameters; whole-numbered ones (the
// window) are searched a step at a time, each value with the continuous ones fitted anew. Evaluations are kept in
// DIR/evaluations.jsonl, so that a fit killed and run again reuses them; the 95 % intervals are profiles.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "eyeplant/experiments/saccade_service.hpp"
#include "eyeplant/io/fit_spec_json.hpp"

namespace eyeplant {

// Plans and executes one evaluation's requests with the cell's settings: in this process or through the servers.
using FitService =
    std::function<void(const SweepCell& cell, const std::vector<PlanRequest>& requests, const SaccadeService::Done&)>;

// A saccade whose movement between the 10 % thresholds covers less than this share of its whole movement (start to
// the run's end) is not one movement (noise or a slack cable split it): it fails, as its measures are a piece's.
inline constexpr double kOneMovementShare = 0.8;

// The objective: the sum over the fitted columns of the mean, over the rows that measure it, of the squared relative
// error (predicted - measured) / measured. `residuals` (if given) receives the relative errors, column by column.
double fit_objective(const FitSpec& spec, const std::vector<FitPrediction>& rows, std::vector<double>* residuals = {});

// The evaluations of one fit, kept in a file of one line each (io/fit_json.hpp: key, parameters, predictions): an
// evaluation found there is reused, a new one appended whole.
class FitEvaluations {
 public:
  using Say = std::function<void(const std::string&)>;
  FitEvaluations(std::filesystem::path file, const FitSpec& spec, FitService service, Say say);
  // The predictions at `values` (the free parameters in the spec's order).
  const std::vector<FitPrediction>& at(std::span<const double> values);
  double objective(std::span<const double> values);
  std::size_t calls() const { return calls_; }
  std::size_t reused() const { return reused_; }  // evaluations of an earlier run (the file's) used
  std::size_t computed() const { return computed_; }
  double seconds_computing() const { return seconds_; }
  // Every call's values and objective, in order.
  const std::vector<std::pair<std::vector<double>, double>>& history() const { return history_; }
  // Set by the fit: what the progress line says is left (an upper bound of the calls to come).
  void expect_calls(std::size_t total) { expected_ = total; }

 private:
  std::filesystem::path file_;
  const FitSpec& spec_;
  FitService service_;
  Say say_;
  std::map<std::string, std::vector<FitPrediction>> held_;
  std::set<std::string> loaded_;  // the keys read from the file not yet asked for
  std::vector<std::pair<std::vector<double>, double>> history_;
  std::size_t calls_ = 0, reused_ = 0, computed_ = 0, expected_ = 0, held_at_start_ = 0;
  double seconds_ = 0.0, best_ = 0.0;
  bool ends_mid_line_ = false;  // the file's last line was cut short: the next starts on a line of its own
};

// Fits the spec's free parameters. `evaluations` holds the cache (and counts the calls).
FitResult run_fit(const FitSpec& spec, FitEvaluations& evaluations);

// DIR/figures/: the data and the fitted model against amplitude (fit_data_model: duration, peak velocity, time to
// peak), and the fitted model's saccades drawn as a paradigm's figures (main sequence, velocity profiles, ...).
// `saccades`: the optimum's saccades, by row (failed ones left out of the paradigm figures).
void write_fit_figures(const std::filesystem::path& dir, const FitSpec& spec, const FitResult& result,
                       const std::vector<PlanRequest>& requests, const std::vector<Saccade>& saccades);

}  // namespace eyeplant
