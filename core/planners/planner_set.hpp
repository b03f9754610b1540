// Everything needed to plan on one plant, owned in one place: the plant model, the equilibrium map and
// (loaded or trained on first use) the surrogate, with one planner of each kind over them: the planner
// registry. Shared, read-only, by every thread that plans; the planners keep their workspaces per call.
#pragma once

#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "planners/linear/linear_planner.hpp"
#include "planners/narx/narx_planner.hpp"
#include "planners/saccade.hpp"
#include "surrogate/default_surrogate.hpp"

namespace eyeplant {

class PlannerSet {
 public:
  // surrogate: a model file, or empty for the plant's cached default (trained when absent).
  explicit PlannerSet(const PlantParams& params, std::filesystem::path surrogate = {}, SurrogateLog log = {},
                      NarxPlannerOptions narx_options = {});

  // The registry: every planner's name, in the order the status and the help list them.
  static const std::vector<std::string>& planner_names();
  // "linear, narx"
  static std::string planner_list();

  const PlantModel& model() const { return model_; }
  // Throws std::invalid_argument naming the known planners for an unknown name; loading the surrogate
  // may throw std::runtime_error (e.g. a file of another plant).
  const Planner& planner(const std::string& name);
  const NarxModel& surrogate();
  // The planner of that name plans the request, and the physics executes the plan.
  Saccade plan_and_execute(const std::string& planner_name, const PlanRequest& request);

 private:
  PlantModel model_;
  PretensionSolver pretension_;
  EquilibriumMap map_;
  LinearPlanner linear_;
  std::filesystem::path surrogate_path_;
  SurrogateLog log_;
  NarxPlannerOptions narx_options_;
  std::once_flag narx_once_;
  std::unique_ptr<NarxModel> surrogate_;
  std::unique_ptr<NarxPlanner> narx_;
};

}  // namespace eyeplant
