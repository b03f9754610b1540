// Pieces every subcommand of `eyeplant` shares: the plant configuration option and error reporting.
#pragma once

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>

#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/common/types.hpp"
#include "eyeplant/io/provenance.hpp"
#include "eyeplant/planners/planner.hpp"
#include "eyeplant/plant/plant_params.hpp"
#include "eyeplant/remote/remote_client.hpp"
#include "eyeplant/report/gnuplot.hpp"
#include "options/cli_options.hpp"

namespace eyeplant::cli {

// What a request sends a server for the file's plant: its whole configuration as compact JSON (the file's fields
// over the seeds' plant, checked here first); empty for no file (each server's own plant).
std::string plant_for_request(const std::string& path);
// Adds --domain N, --dds-config FILE (options/cli_options.hpp) and --discovery-timeout-s.
void add_dds_options(CLI::App& cmd, client::RemoteOptions& o);
// Writes `provenance` beside an output file: out.csv -> out.provenance.json.
void write_provenance_beside(const std::string& path, const nlohmann::json& provenance);
// "1 worker", "2 workers".
std::string counted(unsigned long long n, const std::string& noun);

// "AZ,EL" in degrees.
std::pair<double, double> parse_az_el(const std::string& text, const std::string& option);
// The request of --goal-deg AZ,EL and --from-deg AZ,EL (zero torsion, at rest), with the rest of `base`. Both
// must lie within the plant's goal range in each angle (refused in degrees, before any angle could wrap).
PlanRequest plan_request_from(const std::string& goal_deg, const std::string& from_deg, const PlanRequest& base,
                              const RangeParams& ranges, const std::string& goal_option = "--goal-deg");
// "30,50,70": whole milliseconds.
std::vector<int> parse_durations(const std::string& text);
// Parses "a,b,c" into a vector of three finite numbers; throws CLI::ValidationError otherwise.
Vec3 parse_vec3(const std::string& text, const std::string& option);

// --weights NAME=VALUE,... (the cost table's terms), --beta and --window: what a request changes of the planner's
// default weights.
struct CostOptions {
  std::string weights;
  std::optional<double> beta;
  std::optional<int> window;
};
void add_cost_options(CLI::App& cmd, CostOptions& o);
// Throws CLI::ValidationError naming the known terms for an unknown one.
CostOverrides cost_overrides(const CostOptions& o);

// What every saccade of a run shares: --durations, --hold-ms, --goal and the cost options.
struct PlanOptions {
  std::string durations;
  int hold_ms = 150;
  std::string goal = "3d";  // 3d: the whole orientation (zero torsion); 2d: the line of sight, torsion free
  CostOptions costs;
};
void add_plan_options(CLI::App& cmd, PlanOptions& o);
// A request with those settings (start and goal left at zero).
PlanRequest plan_base(const PlanOptions& o);

// An interrupt (SIGINT, SIGTERM) of a long run: from construction on, the signals wait for a thread of their own
// (threads started later inherit the blocked mask), which prints kept() -- what the run's folder keeps and how to
// resume -- and ends the process with status 130. Everything a run writes is complete when written (rows, then
// renamed trajectories and figures), so stopping at any point keeps what was done. Construct it before any thread.
class InterruptReport {
 public:
  explicit InterruptReport(std::function<std::string()> kept);
  ~InterruptReport();
  InterruptReport(const InterruptReport&) = delete;
  InterruptReport& operator=(const InterruptReport&) = delete;
  // Runs `work`; a file it cannot write (a full disk: WriteError) ends the command with that sentence and kept().
  template <class Work>
  auto keeping(Work&& work) const {
    try {
      return work();
    } catch (const WriteError& e) {
      throw std::runtime_error(std::string(e.what()) + "; " + kept_());
    }
  }

 private:
  std::function<std::string()> kept_;
  std::atomic<bool> over_{false};
  std::thread waiter_;
};
// The sentence of an interrupted saccade run in DIR: how many of `total` saccades saccades.csv keeps, and to resume.
std::string kept_in(const std::filesystem::path& dir, std::size_t total, const std::string& command);

// "[n/N]" and the time left, from the rate of the saccades done since start() (earlier runs' ones not counted).
class ProgressClock {
 public:
  explicit ProgressClock(std::size_t total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  // The n-th done (resumed ones included), new_ of them in this run: "[n/N] ... about 12 s left" parts.
  std::string counter(std::size_t done) const;
  std::string left(std::size_t done, std::size_t new_done) const;

 private:
  std::size_t total_;
  std::chrono::steady_clock::time_point start_;
};
// "resuming: N of M already done in DIR" (nothing when N is 0); "DIR is finished" when N is M.
void say_resumed(std::size_t done, std::size_t total, const std::string& dir);

// --restart: start a folder's run over instead of resuming it.
void add_restart_flag(CLI::App& cmd, bool& restart);

// --figures all|png|none: the report's figures as PNG and PDF (all), PNG alone, or none (summary.json, results.mat
// and the data are written either way).
void add_figures_option(CLI::App& cmd, std::optional<FigureFormats>& figures);

}  // namespace eyeplant::cli
