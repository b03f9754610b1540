// eyeplant-server: the DDS adapter around core. A reader thread takes plan and step requests and only
// decodes and enqueues them; a fixed pool of workers plans and steps, and each reply goes out as soon as
// its work is done; the server's status (id, version, hashes, load) is published with transient-local
// durability and a liveliness lease so that clients find it and see it go.
#pragma once

#include <atomic>
#include <string>

#include <dds/dds.h>

namespace eyeplant::server {

struct ServerOptions {
  std::string id;           // default: host-pid
  dds_domainid_t domain = 42;
  std::string dds_config;   // Cyclone DDS XML
  int workers = 2;
  std::string plant_config; // plant JSON; default the seeds' plant
  std::string surrogate;    // model file; default the plant's cached one (trained when absent)
  int session_idle_s = 300;
  int lease_ms = 1500;
};

// Runs until `stop` becomes true; then answers what is queued with a shutting-down status, finishes the
// work in flight, withdraws its status, and returns.
void run_server(const ServerOptions& options, const std::atomic<bool>& stop);

}  // namespace eyeplant::server
