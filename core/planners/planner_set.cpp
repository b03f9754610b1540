#include "planners/planner_set.hpp"

#include <stdexcept>

namespace eyeplant {

namespace {
PhysicsPlannerOptions lending(SpareThreads* spare) {
  PhysicsPlannerOptions o;
  o.spare_threads = spare;
  return o;
}
}  // namespace

// narx_options' spare threads are lent to the physics planner too.
PlannerSet::PlannerSet(const PlantParams& params, std::filesystem::path surrogate, SurrogateLog log, NarxPlannerOptions narx_options,
                       SurrogateRecipe recipe)
    : model_(params),
      pretension_(model_),
      map_(EquilibriumMap::cached(pretension_)),
      linear_(model_, {}, &map_),
      physics_(model_, lending(narx_options.spare_threads), &map_),
      surrogate_path_(std::move(surrogate)),
      log_(std::move(log)),
      narx_options_(narx_options),
      recipe_(std::move(recipe)) {}

const std::vector<std::string>& PlannerSet::planner_names() {
  static const std::vector<std::string> names(kPlannerKindNames.begin(), kPlannerKindNames.end());
  return names;
}

std::string PlannerSet::planner_list() {
  std::string s;
  for (const std::string& n : planner_names()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

const NarxModel& PlannerSet::surrogate() {
  std::lock_guard lock(narx_mutex_);
  if (!narx_ready_) {
    progress_ = 0.0;
    try {
      surrogate_ = std::make_unique<NarxModel>(
          load_or_train_surrogate(model_, surrogate_path_, log_, recipe_, [this](double f) { progress_ = std::min(f, 0.999); }));
      narx_ = std::make_unique<NarxPlanner>(model_, *surrogate_, narx_options_, &map_);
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

const Planner& PlannerSet::planner(const std::string& name) {
  if (name == linear_.name()) return linear_;
  if (name == physics_.name()) return physics_;
  if (name == "narx") {
    surrogate();
    return *narx_;
  }
  throw std::invalid_argument("unknown planner '" + name + "' (known: " + planner_list() + ")");
}

Saccade PlannerSet::plan_and_execute(const std::string& planner_name, const PlanRequest& request) {
  return eyeplant::plan_and_execute(planner(planner_name), model_, request);
}

bool PlannerSet::ready(const std::string& planner_name) const { return planner_name != "narx" || narx_ready_; }

std::string PlannerSet::surrogate_failure() const {
  std::lock_guard lock(failure_mutex_);
  return failure_;
}

}  // namespace eyeplant
