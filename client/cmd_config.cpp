// `eyeplant config --print`: the effective plant configuration, so a run can be reproduced elsewhere.
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "eyeplant/plant/plant_config.hpp"

namespace eyeplant::cli {

void add_config_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("config", "Show the plant configuration in effect (JSON)");
  auto path = std::make_shared<std::string>();
  auto print = std::make_shared<bool>(false);
  auto hash = std::make_shared<bool>(false);
  add_config_option(*cmd, *path);
  cmd->add_flag("--print", *print, "write the effective configuration as JSON to standard output");
  cmd->add_flag("--hash", *hash, "write the plant hash (what surrogates and caches are keyed on)");
  cmd->callback([=] {
    const PlantParams p = plant_params_or_default(*path);
    if (*hash) std::cout << plant_hash(p) << "\n";
    if (*print || !*hash) std::cout << plant_params_to_json(p).dump(2) << "\n";
  });
}

}  // namespace eyeplant::cli
