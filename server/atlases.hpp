// The plan atlases of the server's own plant (issue 33), built once in the background after its surrogate (cached
// beside it, so a restart loads them): narx's first (seconds), then physics' (a minute or two on one core), on one
// thread of their own at the lowest priority, so that the workers answer from the cold path meanwhile at their usual
// speed; each planner plans from its atlas as soon as that one is ready. Progress goes to the log.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include "eyeplant/planners/planner_set.hpp"

namespace eyeplant::server {

class AtlasBuilds {
 public:
  // Starts at once.
  AtlasBuilds(std::shared_ptr<PlannerSet> plant, const AtlasGrid& grid, std::function<void(const std::string&)> log);
  ~AtlasBuilds();  // cancels a build under way (it ends within one plan) and joins
  AtlasBuilds(const AtlasBuilds&) = delete;
  AtlasBuilds& operator=(const AtlasBuilds&) = delete;

 private:
  std::atomic<bool> quit_{false};
  std::thread thread_;
};

}  // namespace eyeplant::server
