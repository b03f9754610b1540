// The plants a server serves: its own (from --config) and any a request names (a whole plant configuration as
// JSON, checked exactly as --config is), each a PlannerSet keyed by the hash of its whole configuration, at most
// `max` at once besides its own (the least recently used goes; whoever still uses it keeps it until done). A
// plant's surrogate comes from the machine's cache, or is trained there in the background, once per machine; the
// cache on disk is kept under `cache_bytes` (plant/cache.hpp: the least recently used plants' folders go, never one
// held here or being trained).
#pragma once

#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "eyeplant/common/spare_threads.hpp"
#include "eyeplant/planners/planner_set.hpp"
#include "eyeplant/wire/service/convert.hpp"

namespace eyeplant::server {

class Plants {
 public:
  // workers: the server's; a plan borrows one of them to solve durations ahead while it is idle (019).
  Plants(const PlantParams& own, std::filesystem::path own_surrogate, std::size_t max, SurrogateRecipe recipe,
         SurrogateLog log, int workers, std::uintmax_t cache_bytes = std::uintmax_t(512) << 20);

  std::shared_ptr<PlannerSet> own() const { return own_; }
  // The set of a request's plant configuration (empty: the server's own), made at its first request. Throws
  // std::invalid_argument with the sentence of the configuration's checks.
  std::shared_ptr<PlannerSet> get(const std::string& config_json);
  // Every plant held, with its surrogate's state, for the status.
  std::vector<wire::PlantHeld> held() const;
  // The workers' cores: each worker counts itself busy while it works, and plans borrow the idle ones.
  SpareThreads& spare() { return spare_; }

 private:
  struct Entry {
    std::shared_ptr<PlannerSet> set;
    std::chrono::steady_clock::time_point used;
  };
  SpareThreads spare_;  // before the planners, which lend from it
  ShootingOptions shooting_;
  std::shared_ptr<PlannerSet> own_;
  std::string own_key_;
  std::size_t max_;
  std::uintmax_t cache_bytes_;
  SurrogateRecipe recipe_;
  SurrogateLog log_;
  mutable std::mutex m_;
  std::map<std::string, Entry> others_;  // by the hash of the whole configuration (ranges included)
};

}  // namespace eyeplant::server
