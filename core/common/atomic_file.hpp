// Files that others may read while they are written (caches shared by every process on the machine, a batch's
// trajectories, an experiment's results): written beside their place under a name no other writer uses, then renamed
// over it, so that a reader sees the old file or the whole new one, and two writers of the same file never trip over
// each other. A write that fails (a full disk, a read-only folder) leaves no temporary and throws WriteError.
#pragma once

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <stdexcept>
#include <string_view>

namespace eyeplant {

// A file that could not be written whole: its name and errno's, e.g. "cannot write 'summary.json': No space left
// on device (ENOSPC)". Not a fault of the work that produced the content: commands stop on it rather than go on.
class WriteError : public std::runtime_error {
 public:
  WriteError(const std::filesystem::path& path, int error);
  int error() const { return error_; }

 private:
  int error_;
};

// Writes `content` to `path` atomically; throws WriteError naming the file and errno when it cannot.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);
// The same, with the content streamed by `write` (into memory, then written as above).
void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);
// For a library that opens the file itself (matio): `write` writes the temporary it is given and returns false when
// the file it wrote is not whole; then errno is taken from the file system (ENOSPC when it is full, else EIO).
void write_file_atomically_by(const std::filesystem::path& path,
                              const std::function<bool(const std::filesystem::path& tmp)>& write);
// A fresh name beside `path` for a file to be renamed onto it (unique per process, thread and call).
std::filesystem::path temporary_beside(const std::filesystem::path& path);
// Renames `tmp` onto `path`; on failure removes `tmp` and throws WriteError.
void rename_into_place(const std::filesystem::path& tmp, const std::filesystem::path& path);

}  // namespace eyeplant
