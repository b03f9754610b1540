#include "atlases.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <exception>

namespace eyeplant::server {

namespace {
void build(PlannerSet& plant, const AtlasGrid& grid, const std::atomic<bool>& stop,
           const std::function<void(const std::string&)>& log) {
  setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 19);  // this thread alone (Linux): after the workers
  for (const PlannerKind kind : {PlannerKind::Narx, PlannerKind::Physics}) {
    const std::string name(planner_name(kind));
    try {
      const PlanAtlas& a = plant.prepare_atlas(kind, grid, 1, &stop);
      log("plan atlas of " + name + " in use: " + std::to_string(a.solved()) + " of " +
          std::to_string(a.nodes().size()) + " plans (built in " + std::to_string(std::lround(a.build_seconds())) +
          " s); its plans start from it");
    } catch (const std::exception& e) {
      if (stop) return;
      log("no plan atlas of " + name + " (" + e.what() + "); it plans cold");
    }
  }
}
}  // namespace

AtlasBuilds::AtlasBuilds(std::shared_ptr<PlannerSet> plant, const AtlasGrid& grid,
                         std::function<void(const std::string&)> log)
    : thread_([this, plant = std::move(plant), grid, log = std::move(log)] { build(*plant, grid, quit_, log); }) {}

AtlasBuilds::~AtlasBuilds() {
  quit_ = true;
  if (thread_.joinable()) thread_.join();
}

}  // namespace eyeplant::server
