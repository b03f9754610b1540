// Registration of each `eyeplant` subcommand (one file per subcommand).
#pragma once

#include <CLI/CLI.hpp>
#include <vector>

#include "eyeplant/analysis/population.hpp"

namespace eyeplant::cli {

void add_config_command(CLI::App& app);
void add_simulate_command(CLI::App& app);
void add_pretension_command(CLI::App& app);
void add_plan_command(CLI::App& app);
void add_surrogate_command(CLI::App& app);
void add_step_command(CLI::App& app);
void add_batch_command(CLI::App& app);
void add_experiment_command(CLI::App& app);
void add_bridge_command(CLI::App& app);
void add_firmware_command(CLI::App& app);
void add_execute_command(CLI::App& app);
void add_status_command(CLI::App& app);
void add_costs_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_fit_command(CLI::App& app);
void add_view_command(CLI::App& app);
void add_atlas_command(CLI::App& app);
void add_identify_command(CLI::App& app);

// The analysis summary beside the seeds' figures, as a table on standard output.
void print_comparison(const std::vector<SeedComparison>& rows);

}  // namespace eyeplant::cli
