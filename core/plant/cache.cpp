#include "plant/cache.hpp"

#include <cstdlib>
#include <stdexcept>

#include "plant/plant_config.hpp"

namespace eyeplant {

std::filesystem::path cache_root() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "eyeplant";
  if (const char* home = std::getenv("HOME"); home && *home) return std::filesystem::path(home) / ".cache" / "eyeplant";
  throw std::runtime_error("no cache directory: neither XDG_CACHE_HOME nor HOME is set");
}

std::filesystem::path plant_cache_dir(const PlantParams& params) {
  const std::filesystem::path dir = cache_root() / plant_hash(params);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace eyeplant
