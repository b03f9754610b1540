// Files that others may read while they are written (caches shared by every process on the machine, a batch's
// trajectories): written beside their place under a name no other writer uses, then renamed over it, so that a
// reader sees the old file or the whole new one, and two writers of the same file never trip over each other.
#pragma once

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string_view>

namespace eyeplant {

// Writes `content` to `path` atomically; throws std::runtime_error naming the file when it cannot.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);
// The same, with the content streamed by `write`.
void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);
// A fresh name beside `path` for a file to be renamed onto it (unique per process, thread and call).
std::filesystem::path temporary_beside(const std::filesystem::path& path);

}  // namespace eyeplant
