// `eyeplant-bridge`: the robot bridge on its own (the same options as `eyeplant bridge`), for the machine the robot
// is wired to; it links the robot's side only (bridge, robot, pretension, wire).
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cstdio>

#include "bridge/bridge_command.hpp"
#include "eyeplant/common/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "eyeplant-bridge: the DDS robot streams to a robot eye at 1 kHz, with safety clamps, hold and "
      "emergency stop"};
  app.set_version_flag("--version", std::string("eyeplant-bridge ") + eyeplant::kVersion + " (" + eyeplant::kIsa + ")");
  eyeplant::bridge::BridgeCommand o;
  eyeplant::bridge::add_bridge_options(app, o);
  spdlog::set_default_logger(spdlog::stderr_color_mt("eyeplant-bridge"));
  spdlog::set_pattern("%^%l%$: %v");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::fprintf(stderr, "eyeplant-bridge: %s\nRun with --help for the options.\n", e.what());
    return 1;
  }
  try {
    eyeplant::bridge::run_bridge_command(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "eyeplant-bridge: %s\n", e.what());
    return 1;
  }
  return 0;
}
