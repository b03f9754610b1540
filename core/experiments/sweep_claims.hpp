// Which sweep process works on which cell, when several share one output folder (on one host, or on several that
// share a file system): a cell is claimed by creating its claim file exclusively, kept by touching it, and done
// by creating its done file exclusively, so that each cell is done exactly once. A claim that has not been touched
// for the timeout is stale (its process was killed or lost its host) and is taken over by renaming it away, which
// only one process can do. Everything goes through atomic file-system operations, no lock server.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>

namespace eyeplant {

class SweepClaims {
 public:
  // `cells`: the folder of the cell folders; `timeout`: how long an untouched claim stands.
  SweepClaims(std::filesystem::path cells, std::chrono::seconds timeout);
  const std::string& owner() const { return owner_; }  // "host:pid", written into every claim

  bool done(const std::string& cell) const;
  // True when this process now holds the cell: it was open, or its claim was stale and is taken over. False when
  // another process holds it, or it is done.
  bool claim(const std::string& cell);
  // Keeps this process's claim fresh; false when the claim is no longer this process's (it was taken over).
  bool touch(const std::string& cell);
  // Marks the cell done (false if it already was: done twice) and drops the claim.
  bool finish(const std::string& cell);
  // Gives the cell up (its work failed here).
  void release(const std::string& cell);

 private:
  std::filesystem::path claim_file(const std::string& cell) const { return cells_ / cell / "claim"; }
  bool create_exclusively(const std::filesystem::path& path) const;
  std::string holder(const std::string& cell) const;

  std::filesystem::path cells_;
  std::chrono::seconds timeout_;
  std::string owner_;
};

}  // namespace eyeplant
