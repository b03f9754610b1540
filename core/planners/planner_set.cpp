#include "planners/planner_set.hpp"

#include <stdexcept>

namespace eyeplant {

PlannerSet::PlannerSet(const PlantParams& params, std::filesystem::path surrogate, SurrogateLog log,
                       ShootingOptions shooting, SurrogateRecipe recipe)
    : model_(params),
      pretension_(model_),
      map_(EquilibriumMap::cached(pretension_)),
      linear_(model_, {}, &map_),
      physics_(model_, shooting, &map_),
      surrogate_path_(std::move(surrogate)),
      log_(std::move(log)),
      shooting_(shooting),
      recipe_(std::move(recipe)) {}

const NarxModel& PlannerSet::surrogate() {
  std::lock_guard lock(narx_mutex_);
  if (!narx_ready_) {
    progress_ = 0.0;
    try {
      surrogate_ = std::make_unique<NarxModel>(load_or_train_surrogate(
          model_, surrogate_path_, log_, recipe_, [this](double f) { progress_ = std::min(f, 0.999); }));
      narx_ = std::make_unique<NarxPlanner>(model_, *surrogate_, shooting_, &map_);
    } catch (const std::exception& e) {
      progress_ = -1.0;
      std::lock_guard f(failure_mutex_);
      failure_ = e.what();
      throw;
    }
    progress_ = 1.0;
    narx_ready_ = true;
  }
  return *surrogate_;
}

const Planner& PlannerSet::planner(const std::string& name) { return planner(planner_kind_or_throw(name)); }

const Planner& PlannerSet::planner(PlannerKind kind) {
  switch (kind) {
    case PlannerKind::Linear:
      return linear_;
    case PlannerKind::Physics:
      return physics_;
    case PlannerKind::Narx:
      surrogate();
      return *narx_;
  }
  throw std::invalid_argument("unknown planner kind");
}

Saccade PlannerSet::plan_and_execute(const std::string& planner_name, const PlanRequest& request) {
  return eyeplant::plan_and_execute(planner(planner_name), model_, request);
}

std::string PlannerSet::surrogate_failure() const {
  std::lock_guard lock(failure_mutex_);
  return failure_;
}

}  // namespace eyeplant
