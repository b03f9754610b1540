// Pieces every subcommand of `eyeplant` shares: the plant configuration option and error reporting.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "common/types.hpp"
#include "plant/plant_params.hpp"

namespace eyeplant::cli {

// Adds --config FILE to a subcommand; the returned string stays empty when not given.
void add_config_option(CLI::App& cmd, std::string& path);
// The seeds' plant, or the file's.
PlantParams plant_params_or_default(const std::string& path);
// Parses "a,b,c" into a vector of three finite numbers; throws CLI::ValidationError otherwise.
Vec3 parse_vec3(const std::string& text, const std::string& option);

}  // namespace eyeplant::cli
