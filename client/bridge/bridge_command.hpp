// The bridge's command line, one for both programs that run it: `eyeplant-bridge` (the bridge alone, linked only to
// what it uses) and `eyeplant bridge` (the same options and run, as a subcommand of the tool).
#pragma once

#include <CLI/CLI.hpp>

#include "bridge/bridge.hpp"

namespace eyeplant::bridge {

struct BridgeCommand {
  BridgeOptions bridge;
  std::string config;  // the plant's configuration (empty: the seeds')
};

// Adds the bridge's options to `cmd` (a program or a subcommand), bound to `o`.
void add_bridge_options(CLI::App& cmd, BridgeCommand& o);
// The emulated robot's options (its latency, noise and plant), also the emulated firmware's.
void add_emulated_robot_options(CLI::App& cmd, EmulatedRobotOptions& e);
// Runs the bridge until SIGINT or SIGTERM (or its --seconds).
void run_bridge_command(const BridgeCommand& o);

}  // namespace eyeplant::bridge
