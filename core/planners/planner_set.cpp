#include "planners/planner_set.hpp"

#include <stdexcept>

namespace eyeplant {

PlannerSet::PlannerSet(const PlantParams& params, std::filesystem::path surrogate, SurrogateLog log, NarxPlannerOptions narx_options)
    : model_(params),
      pretension_(model_),
      map_(EquilibriumMap::cached(pretension_)),
      linear_(model_, {}, &map_),
      surrogate_path_(std::move(surrogate)),
      log_(std::move(log)),
      narx_options_(narx_options) {}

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
  std::call_once(narx_once_, [this] {
    surrogate_ = std::make_unique<NarxModel>(load_or_train_surrogate(model_, surrogate_path_, log_));
    narx_ = std::make_unique<NarxPlanner>(model_, *surrogate_, narx_options_, &map_);
  });
  return *surrogate_;
}

const Planner& PlannerSet::planner(const std::string& name) {
  if (name == linear_.name()) return linear_;
  if (name == "narx") {
    surrogate();
    return *narx_;
  }
  throw std::invalid_argument("unknown planner '" + name + "' (known: " + planner_list() + ")");
}

Saccade PlannerSet::plan_and_execute(const std::string& planner_name, const PlanRequest& request) {
  return eyeplant::plan_and_execute(planner(planner_name), model_, request);
}

}  // namespace eyeplant
