#include "eyeplant/planners/planner_set.hpp"

#include <algorithm>
#include <optional>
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
      use_cached_atlas(kind);
      return physics_;
    case PlannerKind::Narx:
      surrogate();
      use_cached_atlas(kind);
      return *narx_;
  }
  throw std::invalid_argument("unknown planner kind");
}

ShootingPlanner& PlannerSet::shooting_planner(PlannerKind kind) {
  if (kind == PlannerKind::Physics) return physics_;
  if (kind == PlannerKind::Narx) {
    surrogate();
    return *narx_;
  }
  throw std::invalid_argument("the " + std::string(planner_name(kind)) + " planner has no plan atlas");
}

void PlannerSet::use_cached_atlas(PlannerKind kind) {
  Atlas& a = atlases_[static_cast<std::size_t>(kind)];
  if (a.looked.load()) return;
  std::unique_lock lock(a.mutex, std::try_to_lock);  // one being built: plan cold meanwhile
  if (!lock || a.looked.load()) return;
  ShootingPlanner& p = shooting_planner(kind);
  if (std::optional<PlanAtlas> cached = cached_atlas(p)) {
    a.atlas = std::make_unique<PlanAtlas>(std::move(*cached));
    p.use_warm_starts(a.atlas.get());
    a.progress = 1.0;
  }
  a.looked = true;
}

const PlanAtlas& PlannerSet::prepare_atlas(PlannerKind kind, const AtlasGrid& grid, int threads,
                                           const std::atomic<bool>* cancel) {
  ShootingPlanner& p = shooting_planner(kind);
  Atlas& a = atlases_[static_cast<std::size_t>(kind)];
  std::lock_guard lock(a.mutex);
  if (a.atlas) return *a.atlas;  // an atlas once in use is never replaced: a plan under way may be reading it
  a.progress = 0.0;
  int tenths = 0;  // the log says each tenth built
  auto fraction = [&](double f) {
    a.progress = std::min(f, 0.999);
    if (log_ && f < 1.0 && static_cast<int>(10 * f) > tenths)
      log_("plan atlas of " + p.name() + ": " + std::to_string(10 * (tenths = static_cast<int>(10 * f))) + " % built");
  };
  try {
    a.atlas = std::make_unique<PlanAtlas>(load_or_build_atlas(p, grid, threads, log_, fraction, cancel));
  } catch (...) {
    a.progress = -1.0;
    throw;
  }
  p.use_warm_starts(a.atlas.get());
  a.progress = 1.0;
  a.looked = true;
  return *a.atlas;
}

double PlannerSet::atlas_progress(PlannerKind kind) const {
  return atlases_[static_cast<std::size_t>(kind)].progress.load();
}

std::string PlannerSet::surrogate_failure() const {
  std::lock_guard lock(failure_mutex_);
  return failure_;
}

}  // namespace eyeplant
