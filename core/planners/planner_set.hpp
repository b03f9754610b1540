// Everything needed to plan on one plant, owned in one place: the plant model, the equilibrium map and
// (loaded or trained on first use) the surrogate, with one planner of each kind over them: the planner
// registry (planner_kind.hpp). Shared, read-only, by every thread that plans; the planners keep their workspaces in
// pools of their own.
#pragma once

#include <array>
#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "eyeplant/planners/atlas/atlas_file.hpp"
#include "eyeplant/planners/linear/linear_planner.hpp"
#include "eyeplant/planners/narx/narx_planner.hpp"
#include "eyeplant/planners/physics/physics_planner.hpp"
#include "eyeplant/surrogate/default_surrogate.hpp"

namespace eyeplant {

class PlannerSet {
 public:
  // surrogate: a model file, or empty for the plant's cached one of `recipe` (trained when absent); `shooting`: the
  // options of narx and physics (their spare threads included).
  explicit PlannerSet(const PlantParams& params, std::filesystem::path surrogate = {}, SurrogateLog log = {},
                      ShootingOptions shooting = {}, SurrogateRecipe recipe = SurrogateRecipe::default_recipe());
  PlannerSet(const PlannerSet&) = delete;
  PlannerSet& operator=(const PlannerSet&) = delete;

  const PlantModel& model() const { return model_; }
  // Throws std::invalid_argument naming the known planners for an unknown name. For a planner that needs the
  // surrogate it loads (or trains, which takes a minute) the surrogate first, and may throw std::runtime_error (e.g.
  // a file of another plant).
  const Planner& planner(const std::string& name);
  const Planner& planner(PlannerKind kind);
  const NarxModel& surrogate();

  // For a server, which must not block a worker for a minute: whether the surrogate is loaded (planner(kind) of a
  // kind that needs it answers at once). The server trains on threads of its own (server/trainings.hpp): a set owns
  // no thread, so whichever thread lets go of it last may destroy it.
  bool surrogate_ready() const { return narx_ready_; }
  bool ready(PlannerKind kind) const { return !planner_traits(kind).needs_surrogate || surrogate_ready(); }
  // 1 when the surrogate is loaded, 0..1 while it trains, -1 before.
  double surrogate_progress() const { return progress_.load(); }
  // Why preparing the surrogate failed, or empty.
  std::string surrogate_failure() const;

  // The plan atlas of a nonlinear planner (planners/atlas/): until it is ready that planner plans cold. The first
  // planner(kind) takes the cached one when there is one; prepare_atlas loads or builds it (minutes on the physics:
  // a server does it on a thread of its own, after the surrogate) and from then on its plans start from it; an atlas
  // once in use stays (prepare_atlas returns it, whatever the grid asked). Throws
  // std::invalid_argument for the linear planner, and what the build throws (cancelled: std::runtime_error).
  const PlanAtlas& prepare_atlas(PlannerKind kind, const AtlasGrid& grid = {}, int threads = 1,
                                 const std::atomic<bool>* cancel = nullptr);
  // 1 when that planner's atlas is in use, 0..1 while it is built, -1 before.
  double atlas_progress(PlannerKind kind) const;

 private:
  PlantModel model_;
  PretensionSolver pretension_;
  EquilibriumMap map_;
  LinearPlanner linear_;
  PhysicsPlanner physics_;
  std::filesystem::path surrogate_path_;
  SurrogateLog log_;
  ShootingOptions shooting_;
  SurrogateRecipe recipe_;
  std::mutex narx_mutex_;  // one load or training at a time; planner() waits on it
  std::unique_ptr<NarxModel> surrogate_;
  std::unique_ptr<NarxPlanner> narx_;
  std::atomic<bool> narx_ready_{false};
  std::atomic<double> progress_{-1.0};
  mutable std::mutex failure_mutex_;
  std::string failure_;
  struct Atlas {
    std::mutex mutex;  // one load or build at a time
    std::unique_ptr<PlanAtlas> atlas;
    std::atomic<bool> looked{false};  // the cache was looked at
    std::atomic<double> progress{-1.0};
  };
  std::array<Atlas, kPlannerKinds> atlases_;
  ShootingPlanner& shooting_planner(PlannerKind kind);
  void use_cached_atlas(PlannerKind kind);
};

}  // namespace eyeplant
