// eyeplant-server: owns the plant, the surrogate and the planners, and answers over DDS.
#include <spdlog/cfg/env.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "eyeplant/common/version.hpp"
#include "eyeplant/wire/dds_config.hpp"
#include "server.hpp"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  eyeplant::server::ServerOptions o;
  CLI::App app{"eyeplant-server: plans saccades and steps the eye plant for clients over DDS"};
  app.set_version_flag("--version", std::string("eyeplant-server ") + eyeplant::kVersion + " (" + eyeplant::kIsa + ")");
  app.add_option("--config", o.plant_config, "plant configuration (JSON); default: the seeds' plant")
      ->check(CLI::ExistingFile);
  app.add_option("--domain", o.domain, "DDS domain id")->capture_default_str()->check(CLI::Range(0, 230));
  o.dds_config = eyeplant::wire::default_dds_config();  // the clients' default
  app.add_option("--dds-config", o.dds_config, "Cyclone DDS configuration (XML)")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  app.add_option("--workers", o.workers, "worker threads that plan")->capture_default_str()->check(CLI::Range(1, 64));
  app.add_option("--id", o.id, "server id (default: host-pid); also names its request partition");
  app.add_option("--surrogate", o.surrogate,
                 "surrogate model file (default: the plant's cached one, trained when absent)")
      ->check(CLI::ExistingFile);
  app.add_option("--surrogate-recipe", o.surrogate_recipe,
                 "recipe of the surrogates trained for plants that have none: default, or quick (tests)")
      ->capture_default_str();
  app.add_option("--max-plants", o.max_plants,
                 "plants held at once besides its own (requests name them; the least recently used goes)")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  app.add_option("--cache-mb", o.cache_mb,
                 "the plant cache on disk (surrogates, equilibrium maps) is kept under this; the least recently used "
                 "plants' folders go first, never one in use")
      ->capture_default_str()
      ->check(CLI::Range(1, 1 << 20));
  app.add_option("--trainings", o.trainings,
                 "surrogate trainings at once for plants that requests name (each takes a minute and ~30 MB)")
      ->capture_default_str()
      ->check(CLI::Range(1, 16));
  app.add_option("--trainings-waiting", o.trainings_waiting,
                 "plants that may wait for a training besides those training; a surrogate request for one more new "
                 "plant is refused (over_limit)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  app.add_option("--session-idle-s", o.session_idle_s, "step sessions idle this long expire")
      ->capture_default_str()
      ->check(CLI::Range(1, 86400));
  app.add_option("--lease-ms", o.lease_ms, "liveliness lease of the status")
      ->capture_default_str()
      ->check(CLI::Range(100, 60000));
  app.add_option("--queued-per-client", o.queued_per_client, "requests one client may have waiting for a worker")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  app.add_option("--heavy-plan-ms", o.heavy_plan_ms,
                 "a plan estimated to take longer is heavy: heavy plans hold at most workers - 1 workers at once, so "
                 "that other clients' light plans never wait for them")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1e6));
  app.add_option(
         "--max-plan-ms", o.max_plan_ms,
         "a plan estimated to take longer than this of a worker is refused (invalid_request, with the estimate)")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1e7));
  app.add_option("--replies-per-client", o.replies_per_client,
                 "replies kept for a client whose reply reader has not matched yet")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  app.add_option("--sessions-per-client", o.sessions_per_client, "step sessions one client may hold open")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  app.add_option("--log-summary-s", o.log_summary_s, "seconds between the log's summary lines")
      ->capture_default_str()
      ->check(CLI::Range(1, 86400));
  app.add_option(
         "--atlas", o.atlas,
         "plan atlases of its own plant's narx and physics planners, START,GOAL nodes per axis over the goal "
         "range (e.g. 5,9), built in the background after the surrogate and cached beside it; off (the default) "
         "builds none, and one already cached (`eyeplant atlas`) is used either way")
      ->capture_default_str();
  app.add_flag("--ros2", o.ros2,
               "also answer ROS 2 service clients (rmw_cyclonedds): /eyeplant/plan and /eyeplant/step in the "
               "default partition, the status on /eyeplant/status (ros2/eyeplant_interfaces)");
  std::string log_level;
  app.add_option("--log-level", log_level,
                 "trace, debug (a line per request), info (a summary per minute), warn, error or off; "
                 "default info, or $SPDLOG_LEVEL")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::fprintf(stderr, "eyeplant-server: %s\nRun with --help for the options.\n", e.what());
    return 1;
  }
  spdlog::set_default_logger(spdlog::stderr_color_mt("eyeplant-server"));
  spdlog::set_pattern("%Y-%m-%d %H:%M:%S.%e %^%l%$: %v");
  spdlog::cfg::load_env_levels();  // SPDLOG_LEVEL=debug
  if (!log_level.empty()) spdlog::set_level(spdlog::level::from_str(log_level));
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    eyeplant::server::run_server(o, g_stop);
  } catch (const std::exception& e) {
    std::cerr << "eyeplant-server: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
