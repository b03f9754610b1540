// An exclusive lock on a file, across the processes of a machine (flock): one process does what the lock
// guards (e.g. trains a plant's surrogate into the shared cache) while the others wait, then find it done.
#pragma once

#include <filesystem>
#include <functional>

namespace eyeplant {

class FileLock {
 public:
  // Opens (creating) `path` and waits for the lock; `waiting` (when set) is called once if another holds it.
  explicit FileLock(const std::filesystem::path& path, const std::function<void()>& waiting = {});
  ~FileLock();
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace eyeplant
