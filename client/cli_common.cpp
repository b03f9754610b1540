#include "cli_common.hpp"

#include <cmath>
#include <sstream>

#include "plant/plant_config.hpp"

namespace eyeplant::cli {

void add_config_option(CLI::App& cmd, std::string& path) {
  cmd.add_option("--config", path, "plant configuration (JSON, see `eyeplant config --print`); default: the seeds' plant")
      ->check(CLI::ExistingFile);
}

PlantParams plant_params_or_default(const std::string& path) {
  return path.empty() ? default_plant_params() : load_plant_config(path);
}

Vec3 parse_vec3(const std::string& text, const std::string& option) {
  std::istringstream in(text);
  Vec3 v;
  std::string cell;
  int i = 0;
  while (std::getline(in, cell, ',')) {
    if (i == 3) break;
    try {
      std::size_t used = 0;
      v(i) = std::stod(cell, &used);
      if (used != cell.size() || !std::isfinite(v(i))) throw std::invalid_argument(cell);
    } catch (const std::exception&) {
      throw CLI::ValidationError(option, "'" + text + "' is not three finite numbers separated by commas");
    }
    ++i;
  }
  if (i != 3 || in.rdbuf()->in_avail() > 0)
    throw CLI::ValidationError(option, "'" + text + "' is not three finite numbers separated by commas");
  return v;
}

}  // namespace eyeplant::cli
