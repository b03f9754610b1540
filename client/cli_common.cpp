#include "cli_common.hpp"

#include <pthread.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/common/version.hpp"
#include "eyeplant/io/plan_json.hpp"
#include "eyeplant/io/saccade_table.hpp"
#include "eyeplant/planners/duration_search.hpp"
#include "eyeplant/plant/plant_config.hpp"
#include "eyeplant/plant/plant_ranges.hpp"
#include "eyeplant/report/gnuplot.hpp"

namespace eyeplant::cli {

std::string plant_for_request(const std::string& path) {
  return path.empty() ? std::string() : plant_params_to_json(load_plant_config(path)).dump();
}

void add_dds_options(CLI::App& cmd, client::RemoteOptions& o) {
  add_dds_options(cmd, o.domain, o.dds_config);
  cmd.add_option_function<double>(
         "--discovery-timeout-s",
         [&o](double s) { o.discovery_timeout = std::chrono::milliseconds(static_cast<long>(s * 1000)); },
         "how long to wait for a server (default 30)")
      ->check(CLI::Range(0.1, 3600.0));
}

std::pair<double, double> parse_az_el(const std::string& text, const std::string& option) {
  std::istringstream in(text);
  double az = 0, el = 0;
  char comma = 0;
  if (!(in >> az >> comma >> el) || comma != ',' || !(in >> std::ws).eof() || !std::isfinite(az) || !std::isfinite(el))
    throw CLI::ValidationError(option, "'" + text + "' is not AZ,EL in degrees (two finite numbers)");
  return {az, el};
}

std::vector<int> parse_durations(const std::string& text) {
  std::vector<int> d;
  std::istringstream in(text);
  std::string cell;
  while (std::getline(in, cell, ',')) {
    try {
      std::size_t used = 0;
      d.push_back(std::stoi(cell, &used));
      if (used != cell.size()) throw std::invalid_argument(cell);
    } catch (const std::exception&) {
      throw CLI::ValidationError("--durations", "'" + text + "' is not a comma-separated list of whole milliseconds");
    }
  }
  return d;
}

Vec3 parse_vec3(const std::string& text, const std::string& option) {
  std::istringstream in(text);
  Vec3 v;
  std::string cell;
  int i = 0;
  while (std::getline(in, cell, ',')) {
    if (i == 3) break;
    try {
      std::size_t used = 0;
      v(i) = std::stod(cell, &used);
      if (used != cell.size() || !std::isfinite(v(i))) throw std::invalid_argument(cell);
    } catch (const std::exception&) {
      throw CLI::ValidationError(option, "'" + text + "' is not three finite numbers separated by commas");
    }
    ++i;
  }
  if (i != 3 || in.rdbuf()->in_avail() > 0)
    throw CLI::ValidationError(option, "'" + text + "' is not three finite numbers separated by commas");
  return v;
}

void add_cost_options(CLI::App& cmd, CostOptions& o) {
  cmd.add_option("--weights", o.weights,
                 "cost weights to change, e.g. energy=0,accuracy=30 (terms: " + cost_term_names() +
                     "; `eyeplant costs` lists them)");
  cmd.add_option("--beta", o.beta, "the duration cost's discount beta, 1/ms (000 eq. 20; default 1/147)")
      ->check(non_negative());
  cmd.add_option("--window", o.window,
                 "the accuracy window W, samples of the planner's grid after D (000 eq. 21; default " +
                     std::to_string(kDefaultWindow) + ", physics " + std::to_string(kPhysicsWindow) +
                     " of its 1 ms grid)")
      ->check(CLI::Range(1, kMaxWindow));
}

CostOverrides cost_overrides(const CostOptions& o) {
  CostOverrides c;
  try {
    c = parse_cost_overrides(o.weights);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError("--weights", e.what());
  }
  try {
    if (o.beta) c.set("beta", *o.beta);
    if (o.window) c.set("window", *o.window);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError(o.beta ? "--beta" : "--window", e.what());
  }
  return c;
}

namespace {
void within_goal_range(double az, double el, const RangeParams& ranges, const std::string& option) {
  if (const std::string why = goal_angle_violation(ranges, az, el); !why.empty())
    throw CLI::ValidationError(option, why);
}
}  // namespace

void add_plan_options(CLI::App& cmd, PlanOptions& o) {
  cmd.add_option("--durations", o.durations,
                 "exactly these candidate durations in ms, e.g. 30,50,70, unrefined (default: each planner's own "
                 "search over 30-210 ms, "
                 "refined on its grid: linear sweeps 30:20:210, narx and physics bracket the minimum from " +
                     std::to_string(kBracketStartMs) + " and " + std::to_string(kBracketStartMs + kBracketStepMs) +
                     " ms)");
  cmd.add_option("--hold-ms", o.hold_ms, "fixation after the saccade in the executed commands (100-2000 ms)")
      ->capture_default_str();
  cmd.add_option("--goal", o.goal,
                 "goal kind: 3d (the orientation, zero torsion) or 2d (the line of sight alone; the costs, the "
                 "fixation cost among them, "
                 "choose the end torsion)")
      ->check(CLI::IsMember({std::string(kGoalKindNames[0]), std::string(kGoalKindNames[1])}))
      ->capture_default_str();
  add_cost_options(cmd, o.costs);
}

PlanRequest plan_base(const PlanOptions& o) {
  PlanRequest r;
  if (!o.durations.empty()) r.durations_ms = parse_durations(o.durations);
  r.execution.hold_ms = o.hold_ms;
  r.goal_kind = goal_kind_named(o.goal).value_or(GoalKind::Orientation);
  r.weights = cost_overrides(o.costs);
  return r;
}

PlanRequest plan_request_from(const std::string& goal_deg, const std::string& from_deg, const PlanRequest& base,
                              const RangeParams& ranges, const std::string& goal_option) {
  PlanRequest req = base;
  const auto [az, el] = parse_az_el(goal_deg, goal_option);
  const auto [az0, el0] = parse_az_el(from_deg, "--from-deg");
  within_goal_range(az, el, ranges, goal_option);
  within_goal_range(az0, el0, ranges, "--from-deg");
  req.goal = rvec_from_az_el_deg(az, el);
  req.start = rvec_from_az_el_deg(az0, el0);
  return req;
}

void write_provenance_beside(const std::string& path, const nlohmann::json& provenance) {
  std::filesystem::path p(path);
  p.replace_extension(".provenance.json");
  write_file_atomically(p, provenance.dump(2) + "\n");
}

std::string counted(unsigned long long n, const std::string& noun) {
  std::string s = std::to_string(n);
  s += ' ';
  s += noun;
  if (n != 1) s += 's';
  return s;
}

namespace {
sigset_t interrupt_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}
}  // namespace

InterruptReport::InterruptReport(std::function<std::string()> kept) : kept_(std::move(kept)) {
  const sigset_t set = interrupt_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  waiter_ = std::thread([this, set] {
    int sig = 0;
    // the destructor wakes this thread alone with a SIGTERM of its own, after the run is over
    if (sigwait(&set, &sig) != 0 || over_) return;
    stop_drawing();                                 // a figure half drawn is removed, not left broken
    const auto no_more_rows = hold_saccade_rows();  // until the exit: what is said kept is what is kept
    std::fflush(stdout);
    std::fprintf(stderr, "\ninterrupted (%s): %s\n", sig == SIGINT ? "SIGINT" : "SIGTERM", kept_().c_str());
    std::fflush(stderr);
    std::_Exit(130);
  });
}

InterruptReport::~InterruptReport() {
  over_ = true;  // the run is over: a signal from here on only wakes the waiter
  pthread_kill(waiter_.native_handle(), SIGTERM);
  waiter_.join();
  const sigset_t set = interrupt_signals();
  pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
}

std::string kept_in(const std::filesystem::path& dir, std::size_t total, const std::string& command) {
  std::size_t done = 0;
  try {
    if (std::filesystem::exists(dir / "saccades.csv")) done = primary_rows(read_saccade_table(dir));
  } catch (const std::exception&) {
  }
  return std::to_string(done) + " of " + std::to_string(total) + " saccades are kept in " + dir.string() +
         " (saccades.csv, trajectories/); run `" + command + "` again to resume (--restart starts over)";
}

std::string ProgressClock::counter(std::size_t done) const {
  return "[" + std::to_string(done) + (total_ > 0 ? "/" + std::to_string(total_) : std::string()) + "]";
}

std::string ProgressClock::left(std::size_t done, std::size_t new_done) const {
  if (total_ == 0) return "count of plans not known ahead";
  if (done >= total_) return "done";
  if (new_done == 0) return "time left not known yet";
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double left = s / static_cast<double>(new_done) * static_cast<double>(total_ - done);
  char text[48];
  if (left < 90.0)
    std::snprintf(text, sizeof text, "about %.0f s left", std::ceil(left));
  else
    std::snprintf(text, sizeof text, "about %.0f min left", std::ceil(left / 60.0));
  return text;
}

void say_resumed(std::size_t done, std::size_t total, const std::string& dir) {
  if (done == 0) return;
  if (done >= total)
    std::printf(
        "%s is finished: all %zu saccades were done by an earlier run (--restart does them again); analysing them\n",
        dir.c_str(), total);
  else
    std::printf("resuming: %zu of %zu already done in %s\n", done, total, dir.c_str());
  std::fflush(stdout);
}

void add_restart_flag(CLI::App& cmd, bool& restart) {
  cmd.add_flag(
      "--restart", restart,
      "start over: remove the results a run left in the output directory (saccades.csv, trajectories/, summary.json, "
      "results.mat, figures/) instead of resuming it; needed when the folder was made with other options");
}

void add_figures_option(CLI::App& cmd, std::optional<FigureFormats>& figures) {
  cmd.add_option_function<std::string>(
         "--figures",
         [&figures](const std::string& v) {
           figures = v == "none"  ? std::nullopt
                     : v == "png" ? std::optional(FigureFormats::Png)
                                  : std::optional(FigureFormats::PngAndPdf);
         },
         "figures/ as PNG and PDF (all), PNG alone (png: a PDF of many points costs several times its PNG) or none "
         "(the numbers stand alone)")
      ->check(CLI::IsMember({"all", "png", "none"}))
      ->default_str("all");
}

}  // namespace eyeplant::cli
