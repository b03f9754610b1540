#include "eyeplant/common/data_dir.hpp"

#include <system_error>

namespace eyeplant {

std::filesystem::path shared_data_dir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path beside = exe.parent_path().parent_path() / "share" / "eyeplant";
    if (std::filesystem::is_directory(beside, ec)) return beside;
  }
  const std::filesystem::path installed = EYEPLANT_INSTALLED_DATA_DIR;
  if (std::filesystem::is_directory(installed, ec)) return installed;
  return {};
}

}  // namespace eyeplant
