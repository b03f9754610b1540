// eyeplant-server: the DDS adapter around core, as a library (the program is main.cpp). The endpoint decodes
// requests and hands them to one queue; the dispatcher's workers plan and step; replies go back through the
// endpoint as soon as each is done; the server's status (id, version, hashes, load, capabilities from the
// planner registry) is published with transient-local durability and a liveliness lease so that clients find
// it and see it go.
#pragma once

#include <dds/dds.h>

#include <atomic>
#include <string>

namespace eyeplant::server {

struct ServerOptions {
  std::string id;  // default: host-pid
  dds_domainid_t domain = 42;
  std::string dds_config;  // Cyclone DDS XML
  int workers = 2;
  std::string plant_config;                  // plant JSON; default the seeds' plant
  std::string surrogate;                     // model file; default the plant's cached one (trained when absent)
  std::string surrogate_recipe = "default";  // of the surrogates it trains for plants without one (`quick` for tests)
  int max_plants = 8;                        // plants held at once besides its own (the least recently used goes)
  int cache_mb = 512;                        // the plant cache on disk (surrogates, maps) kept under this
  int trainings = 1;                         // surrogate trainings at once for the plants requests name
  int trainings_waiting = 8;  // plants that may wait for one; a surrogate request for one more is refused
  int session_idle_s = 300;
  int lease_ms = 1500;
  // What one client (one DDS participant) may hold at this server at once: requests waiting for a worker,
  // replies waiting for its reply reader, and open step sessions.
  int queued_per_client = 256;
  int replies_per_client = 256;
  int sessions_per_client = 64;
  // A plan estimated to take longer (plan_cost.hpp) is heavy: heavy plans hold at most workers - 1 workers at once,
  // so that another client's light plan waits for light work only (issue 35: 0.5 s at most on two workers).
  double heavy_plan_ms = 250.0;
  // A plan estimated to take longer is refused (invalid_request, with the estimate; over_limit would be retried by
  // clients, and the same request is over the budget again): the heaviest valid plan, a 2D goal on
  // the physics with 64 candidates up to 1000 ms, is estimated at about 22 s.
  double max_plan_ms = 30000.0;
  int log_summary_s = 60;  // the period of the log's summary line (served, failed, p50 plan time, queue depth)
  bool ros2 = false;       // also answer ROS 2 service clients (server/endpoint.hpp)
  // The plan atlases of its own plant, START,GOAL nodes per axis (server/atlases.hpp), or "off".
  // Off by default: on this 2-core machine they bought narx 1.2-1.4x and physics ~1x (docs/model.md "Plan atlas")
  // for about 80 s of a core at a plant's first start; an atlas already cached (eyeplant atlas) is used either way.
  std::string atlas = "off";
};

// Runs until `stop` becomes true; then withdraws its status, answers what is queued with a shutting-down
// status, finishes the work in flight, and returns.
void run_server(const ServerOptions& options, const std::atomic<bool>& stop);

// "plan:linear,narx,physics step:physics,surrogate", from the planner registry, then " ros2" when it serves ROS 2 too.
std::string server_capabilities(bool ros2 = false);

}  // namespace eyeplant::server
