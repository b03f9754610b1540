// Registration of each `eyeplant` subcommand (one file per subcommand).
#pragma once

#include <CLI/CLI.hpp>

namespace eyeplant::cli {

void add_config_command(CLI::App& app);
void add_simulate_command(CLI::App& app);
void add_pretension_command(CLI::App& app);
void add_plan_command(CLI::App& app);
void add_surrogate_command(CLI::App& app);
void add_step_command(CLI::App& app);
void add_batch_command(CLI::App& app);

}  // namespace eyeplant::cli
