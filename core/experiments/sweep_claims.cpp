#include "eyeplant/experiments/sweep_claims.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <fstream>
#include <sstream>

namespace eyeplant {

namespace {
std::string host_and_pid() {
  char host[128] = {0};
  gethostname(host, sizeof host - 1);
  return std::string(host) + ":" + std::to_string(getpid());
}
}  // namespace

SweepClaims::SweepClaims(std::filesystem::path cells, std::chrono::seconds timeout)
    : cells_(std::move(cells)), timeout_(timeout), owner_(host_and_pid()) {}

bool SweepClaims::create_exclusively(const std::filesystem::path& path) const {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return false;
  const std::string line = owner_ + "\n";
  const bool ok = ::write(fd, line.data(), line.size()) == static_cast<ssize_t>(line.size());
  ::close(fd);
  return ok;
}

std::string SweepClaims::holder(const std::string& cell) const {
  std::ifstream in(claim_file(cell));
  std::string who;
  std::getline(in, who);
  return who;
}

bool SweepClaims::done(const std::string& cell) const { return std::filesystem::exists(cells_ / cell / "done"); }

bool SweepClaims::claim(const std::string& cell) {
  std::filesystem::create_directories(cells_ / cell);
  if (done(cell)) return false;
  auto won = [&] {  // a cell finished between the look at `done` and the claim is not this process's to do
    if (!done(cell)) return true;
    release(cell);
    return false;
  };
  if (create_exclusively(claim_file(cell))) return won();
  struct stat st {};
  if (::stat(claim_file(cell).c_str(), &st) != 0) return false;  // released meanwhile: the next look claims it
  const auto age = std::chrono::system_clock::now() - std::chrono::system_clock::from_time_t(st.st_mtime);
  if (age < timeout_) return false;
  // stale: whoever renames it away takes it over; the others' renames find nothing
  static std::atomic<unsigned> n{0};
  const std::filesystem::path away = cells_ / cell / ("claim.stale." + owner_ + "." + std::to_string(n++));
  if (::rename(claim_file(cell).c_str(), away.c_str()) != 0) return false;
  std::filesystem::remove(away);
  return create_exclusively(claim_file(cell)) && won();
}

bool SweepClaims::touch(const std::string& cell) {
  if (holder(cell) != owner_) return false;
  return ::utimensat(AT_FDCWD, claim_file(cell).c_str(), nullptr, 0) == 0;
}

bool SweepClaims::finish(const std::string& cell) {
  const bool first = create_exclusively(cells_ / cell / "done");
  release(cell);
  return first;
}

void SweepClaims::release(const std::string& cell) {
  if (holder(cell) == owner_) std::filesystem::remove(claim_file(cell));
}

}  // namespace eyeplant
