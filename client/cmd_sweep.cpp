// `eyeplant sweep SPEC.json --out DIR`: one experiment in every cell of a spec (io/sweep_spec_json.hpp), each
// cell the files of `eyeplant experiment` in DIR/cells/<id>/, through the servers (or in this process with
// --local), then DIR/sweep.csv, sweep.json, sweep.mat and the figures. Several sweep processes on one DIR share the
// cells (experiments/sweep_claims.hpp): each claims cells, a killed one's are taken over, a rerun resumes, and
// every cell is done once.
#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <set>
#include <thread>

#include "cli_common.hpp"
#include "commands.hpp"
#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/experiments/experiment_run.hpp"
#include "eyeplant/experiments/sweep_claims.hpp"
#include "eyeplant/experiments/sweep_results.hpp"
#include "eyeplant/planners/planner_set.hpp"
#include "eyeplant/remote/remote_saccades.hpp"
#include "eyeplant/surrogate/narx.hpp"

namespace eyeplant::cli {

namespace {
struct SweepCmd {
  std::string spec, out;
  int parallel = 2, in_flight = 8, claim_timeout_s = 60;
  bool local = false;
  ReportOptions report;  // each cell's
  client::RemoteOptions dds;
};

class Sweep {
 public:
  Sweep(const SweepCmd& o, SweepSpec spec)
      : o_(o), spec_(std::move(spec)), dir_(o.out), claims_(dir_ / "cells", std::chrono::seconds(o.claim_timeout_s)) {}

  void run() {
    hold_spec_in(dir_, spec_.source, "sweep");
    std::filesystem::create_directories(dir_ / "cells");
    std::size_t done = 0;
    for (const SweepCell& c : spec_.cells) done += claims_.done(c.id);
    spdlog::info("sweep of {} cell(s) into {} ({} done already); this process ({}) runs {} at a time {}",
                 spec_.cells.size(), dir_.string(), done, claims_.owner(), o_.parallel,
                 o_.local ? "in process" : "through the servers");
    // each worker's client, its servers found before any thread starts: no server is the command's error
    std::vector<std::unique_ptr<client::RemoteClient>> clients(static_cast<std::size_t>(o_.parallel));
    if (!o_.local)
      for (auto& c : clients) {
        c = std::make_unique<client::RemoteClient>(o_.dds);
        c->wait_for_servers();
      }
    started_ = std::chrono::steady_clock::now();
    std::thread keeper([this] { keep(); });
    std::vector<std::thread> workers;
    for (auto& c : clients) workers.emplace_back([this, client = c.get()] { work(client); });
    for (auto& t : workers) t.join();
    {
      std::lock_guard lock(m_);
      stopping_ = true;
    }
    cv_.notify_all();
    keeper.join();
    if (!errors_.empty())
      throw std::runtime_error(std::to_string(errors_.size()) + " cell(s) failed here: " + errors_.front() +
                               (halted_ ? "; the sweep stopped; run it again to resume" : "; run it again to retry"));
    const std::size_t rows = write_sweep_results(dir_, spec_);
    std::printf("sweep: %zu cell(s) done; %s (sweep.csv, sweep.json, sweep.mat, figures/, cells/)\n", rows,
                dir_.c_str());
  }

 private:
  // Until every cell is done or failed here: claim one and run it; when none is open, wait for the others' (or take
  // theirs over). A cell that failed here is not tried again by this process (a rerun does); an error that is not a
  // cell's own (a full disk) stops every worker.
  void work(client::RemoteClient* client) {
    for (;;) {
      bool all_done = true, claimed = false;
      for (const SweepCell& c : spec_.cells) {
        if (halted() || claims_.done(c.id) || failed_here(c.id)) continue;
        all_done = false;
        if (!claim(c.id)) continue;
        claimed = true;
        run_cell(c, client);
        break;
      }
      if (all_done || halted()) return;
      if (!claimed) {
        std::unique_lock lock(m_);
        if (cv_.wait_for(lock, std::chrono::seconds(1), [&] { return halted_; })) return;
      }
    }
  }

  bool halted() {
    std::lock_guard lock(m_);
    return halted_;
  }
  bool failed_here(const std::string& id) {
    std::lock_guard lock(m_);
    return failed_.count(id) > 0;
  }

  bool claim(const std::string& id) {
    std::lock_guard lock(m_);
    if (mine_.count(id) || !claims_.claim(id)) return false;
    mine_.insert(id);
    return true;
  }

  void run_cell(const SweepCell& c, client::RemoteClient* client) {
    ExperimentSetup s;
    s.name = c.experiment;
    s.goals_file = c.goals_file;
    s.seed = c.seed;
    s.out = dir_ / "cells" / c.id;
    s.base = c.base;
    s.plant = c.plant;
    s.provenance = provenance(c.plant, c.planner, "", c.seed, c.base);
    s.provenance.sweep_cell = c.id;
    s.provenance.sweep_params = c.params.dump();
    s.provenance.claimed_by = claims_.owner();
    // a claim lost to a takeover stops the cell's work here: the other process does it
    const ExperimentProgress progress = [&](std::size_t, const std::string&, const Saccade* r, const std::string&) {
      if (r) ++plans_;
      std::lock_guard lock(m_);
      if (!mine_.count(c.id)) throw std::runtime_error("the claim of cell " + c.id + " was taken over");
    };
    try {
      if (o_.local) {
        PlannerSet set(c.plant);
        LocalSaccades saccades(set.planner(c.planner), set.model());
        write_experiment_report(s.out, run_experiment(s, &saccades, local_physics(set.model()), progress), o_.report);
      } else {
        client::RemoteSaccades saccades(*client, c.planner, o_.in_flight, c.plant_json);
        write_experiment_report(
            s.out, run_experiment(s, &saccades, client::remote_physics(*client, c.plant_json), progress), o_.report);
      }
      std::lock_guard lock(m_);
      if (mine_.erase(c.id) && !claims_.finish(c.id)) spdlog::error("cell {} was done twice", c.id);
      ++cells_done_here_;
    } catch (const std::exception& e) {
      // a file that could not be written (a full disk) is not the cell's fault: every cell would fail the same way
      const bool not_the_cells = dynamic_cast<const WriteError*>(&e) != nullptr ||
                                 dynamic_cast<const std::filesystem::filesystem_error*>(&e) != nullptr;
      std::lock_guard lock(m_);
      const bool lost = !mine_.count(c.id);
      if (!lost) {
        mine_.erase(c.id);
        claims_.release(c.id);
        failed_.insert(c.id);
        errors_.push_back("cell " + c.id + ": " + e.what());
      }
      halted_ = halted_ || not_the_cells;
      spdlog::warn("cell {} stopped here: {}{}", c.id, e.what(), not_the_cells ? "; the sweep stops" : "");
      cv_.notify_all();
    }
  }

  // Keeps this process's claims fresh and says how far the sweep is, every few seconds.
  void keep() {
    const auto every = std::chrono::milliseconds(std::max(250, o_.claim_timeout_s * 1000 / 4));
    auto last_print = std::chrono::steady_clock::now();
    std::unique_lock lock(m_);
    while (!cv_.wait_for(lock, std::min(every, std::chrono::milliseconds(2000)), [&] { return stopping_; })) {
      for (auto it = mine_.begin(); it != mine_.end();)
        if (claims_.touch(*it)) {
          ++it;
        } else {
          spdlog::warn("the claim of cell {} was taken over by another process", *it);
          it = mine_.erase(it);
        }
      if (std::chrono::steady_clock::now() - last_print < std::chrono::seconds(2)) continue;
      last_print = std::chrono::steady_clock::now();
      std::size_t done = 0;
      for (const SweepCell& c : spec_.cells) done += claims_.done(c.id);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
      const double rate = static_cast<double>(plans_.load()) / std::max(1e-9, s);
      const double left = cells_done_here_ > 0 ? s / static_cast<double>(cells_done_here_) *
                                                     static_cast<double>(spec_.cells.size() - done) / o_.parallel
                                               : NAN;
      std::printf("sweep: %zu of %zu cells done (%zu running here), %.0f plans/s here, %s\n", done, spec_.cells.size(),
                  mine_.size(), rate,
                  std::isfinite(left) ? ("about " + std::to_string(static_cast<int>(left)) + " s left").c_str()
                                      : "time left not known yet");
      std::fflush(stdout);
    }
  }

  const SweepCmd& o_;
  SweepSpec spec_;
  std::filesystem::path dir_;
  SweepClaims claims_;
  std::mutex m_;
  std::condition_variable cv_;
  std::set<std::string> mine_;
  std::vector<std::string> errors_;
  std::set<std::string> failed_;  // cells that failed in this process: not tried again here
  bool halted_ = false;           // an error that is not a cell's own: no more cells here
  bool stopping_ = false;
  std::atomic<long> plans_{0};
  std::size_t cells_done_here_ = 0;
  std::chrono::steady_clock::time_point started_;
};
}  // namespace

void add_sweep_command(CLI::App& app) {
  auto o = std::make_shared<SweepCmd>();
  auto* cmd = app.add_subcommand(
      "sweep",
      "Run an experiment over a grid of planner options, weights, plants and seeds (SPEC.json), through the "
      "servers; several sweep processes may share DIR");
  cmd->add_option("spec", o->spec, "the sweep's spec (JSON; see docs/experiments.md, \"Sweeps\")")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out,
                  "output directory (cells/<id>/ and sweep.csv, .json, .mat, figures/); an existing one is resumed")
      ->required();
  cmd->add_option("--parallel", o->parallel, "cells this process runs at once")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_option("--in-flight", o->in_flight, "requests outstanding at once per cell")
      ->capture_default_str()
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--claim-timeout-s", o->claim_timeout_s,
                  "a cell claimed by a process that has not touched its claim this long is taken over")
      ->capture_default_str()
      ->check(CLI::Range(2, 86400));
  add_figures_option(*cmd, o->report.figures);
  cmd->add_flag("--local", o->local, "run the cells in this process instead of through the servers");
  add_dds_options(*cmd, o->dds);
  cmd->callback([o] { Sweep(*o, load_sweep_spec(o->spec, experiment_names())).run(); });
}

}  // namespace eyeplant::cli
