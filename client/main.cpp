// eyeplant: the command-line tool over the eye-plant core.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "commands.hpp"
#include "common/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"eyeplant: simulation of a six-cable biomimetic robotic eye"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("eyeplant ") + eyeplant::kVersion);
  eyeplant::cli::add_config_command(app);
  eyeplant::cli::add_simulate_command(app);
  eyeplant::cli::add_pretension_command(app);
  eyeplant::cli::add_plan_command(app);
  eyeplant::cli::add_surrogate_command(app);
  eyeplant::cli::add_step_command(app);
  eyeplant::cli::add_batch_command(app);
  eyeplant::cli::add_experiment_command(app);
  eyeplant::cli::add_bridge_command(app);
  eyeplant::cli::add_firmware_command(app);
  eyeplant::cli::add_execute_command(app);
  eyeplant::cli::add_status_command(app);
  spdlog::set_default_logger(spdlog::stderr_color_mt("eyeplant"));
  spdlog::set_pattern("%^%l%$: %v");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "eyeplant " << (app.get_subcommands().empty() ? "" : app.get_subcommands().front()->get_name() + ": ")
              << e.what() << "\n";
    return 1;
  }
  return 0;
}
