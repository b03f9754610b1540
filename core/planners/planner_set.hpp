// Everything needed to plan on one plant, owned in one place: the plant model, the equilibrium map and
// (loaded or trained on first use) the surrogate, with one planner of each kind over them: the planner
// registry (planner_kind.hpp). Shared, read-only, by every thread that plans; the planners keep their workspaces in
// pools of their own.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "planners/linear/linear_planner.hpp"
#include "planners/narx/narx_planner.hpp"
#include "planners/physics/physics_planner.hpp"
#include "planners/saccade.hpp"
#include "surrogate/default_surrogate.hpp"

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
  // The planner of that name plans the request, and the physics executes the plan.
  Saccade plan_and_execute(const std::string& planner_name, const PlanRequest& request);

  // For a server, which must not block a worker for a minute: whether the surrogate is loaded (planner(kind) of a
  // kind that needs it answers at once). The server trains on threads of its own (server/trainings.hpp): a set owns
  // no thread, so whichever thread lets go of it last may destroy it.
  bool surrogate_ready() const { return narx_ready_; }
  bool ready(PlannerKind kind) const { return !planner_traits(kind).needs_surrogate || surrogate_ready(); }
  // 1 when the surrogate is loaded, 0..1 while it trains, -1 before.
  double surrogate_progress() const { return progress_.load(); }
  // Why preparing the surrogate failed, or empty.
  std::string surrogate_failure() const;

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
};

}  // namespace eyeplant
