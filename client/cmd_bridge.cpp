// `eyeplant bridge`: the live loop between the DDS robot streams and a robot eye (emulated, or on a serial line); the
// same options and run as the program `eyeplant-bridge` (bridge/bridge_command.hpp).
#include "bridge/bridge_command.hpp"
#include "commands.hpp"

namespace eyeplant::cli {

void add_bridge_command(CLI::App& app) {
  auto o = std::make_shared<bridge::BridgeCommand>();
  auto* cmd = app.add_subcommand(
      "bridge", "Bridge the DDS robot streams to a robot eye at 1 kHz, with safety clamps, hold and emergency stop");
  bridge::add_bridge_options(*cmd, *o);
  cmd->callback([o] { bridge::run_bridge_command(*o); });
}

}  // namespace eyeplant::cli
