#include "eyeplant/plant/cache.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "eyeplant/plant/plant_config.hpp"

namespace eyeplant {

namespace fs = std::filesystem;

fs::path cache_root() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return fs::path(xdg) / "eyeplant";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache" / "eyeplant";
  throw std::runtime_error("no cache directory: neither XDG_CACHE_HOME nor HOME is set");
}

fs::path plant_cache_dir(const PlantParams& params) {
  const fs::path dir = cache_root() / plant_hash(params);
  fs::create_directories(dir);
  std::error_code ignored;  // a cache on a read-only medium is still read
  fs::last_write_time(dir, fs::file_time_type::clock::now(), ignored);
  return dir;
}

namespace {
struct Folder {
  fs::path path;
  fs::file_time_type used;
  std::uintmax_t bytes = 0;
  bool locked = false;  // a lock in it is held by a process (a training)
};

bool lock_held(const fs::path& lock) {
  const int fd = ::open(lock.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0;
  ::close(fd);  // releases it when it was free
  return held;
}

Folder folder(const fs::path& dir) {
  Folder f{dir, fs::last_write_time(dir), 0, false};
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec)) {
    if (!e.is_regular_file(ec)) continue;
    f.bytes += e.file_size(ec);
    if (e.path().extension() == ".lock") f.locked = f.locked || lock_held(e.path());
  }
  return f;
}
}  // namespace

std::vector<std::string> prune_cache(std::uintmax_t max_bytes, const std::set<std::string>& keep) {
  std::vector<Folder> folders;
  std::uintmax_t total = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(cache_root(), ec))
    if (e.is_directory(ec)) {
      folders.push_back(folder(e.path()));
      total += folders.back().bytes;
    }
  std::sort(folders.begin(), folders.end(), [](const Folder& a, const Folder& b) { return a.used < b.used; });
  std::vector<std::string> removed;
  for (const Folder& f : folders) {
    if (total <= max_bytes) break;
    const std::string hash = f.path.filename().string();
    if (keep.count(hash) || f.locked) continue;
    if (fs::remove_all(f.path, ec) == static_cast<std::uintmax_t>(-1) || ec) continue;
    total -= f.bytes;
    removed.push_back(hash);
  }
  return removed;
}

}  // namespace eyeplant
