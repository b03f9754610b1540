// The command-line pieces every program of client/ shares (the `eyeplant` tool and `eyeplant-bridge`): number checks,
// the plant's --config, the DDS domain and configuration, and the stop flag of a loop run until a signal.
#pragma once

#include <dds/dds.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <string>

#include "eyeplant/plant/plant_params.hpp"

namespace eyeplant::cli {

// Number checks that name the bound in a short sentence (CLI11's own print the largest double in 300 digits).
const CLI::Validator& non_negative();
const CLI::Validator& positive();

// Adds --config FILE to a subcommand; the returned string stays empty when not given.
void add_config_option(
    CLI::App& cmd, std::string& path,
    const std::string& help = "plant configuration (JSON, see `eyeplant config --print`); default: the seeds' plant");
// The seeds' plant, or the file's.
PlantParams plant_params_or_default(const std::string& path);

// Adds --domain N and --dds-config FILE (default: $EYEPLANT_DDS_CONFIG, else the shipped loopback configuration,
// wire/dds_config.hpp).
void add_dds_options(CLI::App& cmd, dds_domainid_t& domain, std::string& dds_config);

// A loop that runs until SIGINT or SIGTERM (the bridge, the emulated firmware): the flag the signals set, from the
// first call on.
const std::atomic<bool>& stop_flag_on_signals();

}  // namespace eyeplant::cli
