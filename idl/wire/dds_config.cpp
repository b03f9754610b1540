#include "eyeplant/wire/dds_config.hpp"

#include <cstdlib>
#include <filesystem>

#include "eyeplant/common/data_dir.hpp"

namespace eyeplant::wire {

std::string default_dds_config() {
  if (const char* env = std::getenv("EYEPLANT_DDS_CONFIG"); env && *env) return env;
  const std::filesystem::path dir = shared_data_dir();
  if (dir.empty()) return {};
  const std::filesystem::path loopback = dir / "dds" / "loopback.xml";
  std::error_code ec;
  return std::filesystem::exists(loopback, ec) ? loopback.string() : std::string();
}

}  // namespace eyeplant::wire
