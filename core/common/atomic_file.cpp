#include "eyeplant/common/atomic_file.hpp"

#include <fcntl.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <sstream>
#include <string>

namespace eyeplant {

namespace {
std::string said(const std::filesystem::path& path, int error) {
  const char* name = strerrorname_np(error);
  return "cannot write '" + path.string() + "': " + std::strerror(error) + " (" + (name ? name : "errno") + " " +
         std::to_string(error) + ")";
}

void remove_quietly(const std::filesystem::path& p) {
  std::error_code ignored;
  std::filesystem::remove(p, ignored);
}

// Writes all of `content` to a new file `tmp`; the errno of the first failure, or 0.
int write_whole(const std::filesystem::path& tmp, std::string_view content) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return errno;
  int error = 0;
  for (std::size_t done = 0; done < content.size() && error == 0;) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno != EINTR) error = errno;
    if (n > 0) done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0 && error == 0) error = errno;
  return error;
}
}  // namespace

WriteError::WriteError(const std::filesystem::path& path, int error)
    : std::runtime_error(said(path, error)), error_(error) {}

std::filesystem::path temporary_beside(const std::filesystem::path& path) {
  static std::atomic<unsigned long> counter{0};
  return path.string() + ".tmp." + std::to_string(getpid()) + "." + std::to_string(counter.fetch_add(1));
}

void rename_into_place(const std::filesystem::path& tmp, const std::filesystem::path& path) {
  if (::rename(tmp.c_str(), path.c_str()) == 0) return;
  const int error = errno;
  remove_quietly(tmp);
  throw WriteError(path, error);
}

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path tmp = temporary_beside(path);
  if (const int error = write_whole(tmp, content)) {
    remove_quietly(tmp);
    throw WriteError(path, error);
  }
  rename_into_place(tmp, path);
}

void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  std::ostringstream content;
  write(content);
  write_file_atomically(path, content.view());
}

void write_file_atomically_by(const std::filesystem::path& path,
                              const std::function<bool(const std::filesystem::path& tmp)>& write) {
  const std::filesystem::path tmp = temporary_beside(path);
  bool whole = false;
  try {
    whole = write(tmp);
  } catch (...) {
    remove_quietly(tmp);
    throw;
  }
  if (!whole) {
    struct statvfs fs {};  // read while the cut file still takes its room
    const bool full = ::statvfs(tmp.c_str(), &fs) == 0 && fs.f_bavail * fs.f_frsize < (1u << 20);
    remove_quietly(tmp);
    throw WriteError(path, full ? ENOSPC : EIO);
  }
  rename_into_place(tmp, path);
}

}  // namespace eyeplant
