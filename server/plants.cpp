#include "plants.hpp"

#include <algorithm>
#include <set>

#include "eyeplant/plant/cache.hpp"
#include "eyeplant/plant/plant_config.hpp"

namespace eyeplant::server {

namespace {
ShootingOptions lending(SpareThreads& spare) {
  ShootingOptions o;
  o.spare_threads = &spare;
  return o;
}
}  // namespace

Plants::Plants(const PlantParams& own, std::filesystem::path own_surrogate, std::size_t max, SurrogateRecipe recipe,
               SurrogateLog log, int workers, std::uintmax_t cache_bytes)
    : spare_(std::max(1, workers), 1),
      shooting_(lending(spare_)),
      own_(std::make_shared<PlannerSet>(own, std::move(own_surrogate), log, shooting_, recipe)),
      own_key_(plant_config_hash(own)),
      max_(max),
      cache_bytes_(cache_bytes),
      recipe_(std::move(recipe)),
      log_(std::move(log)) {}

std::shared_ptr<PlannerSet> Plants::get(const std::string& config_json) {
  if (config_json.empty()) return own_;
  nlohmann::json j = nlohmann::json::parse(config_json, nullptr, false);
  if (j.is_discarded()) throw std::invalid_argument("the request's plant configuration is not valid JSON");
  const PlantParams params = plant_params_from_json(j);  // the sentence of --config's checks
  const std::string key = plant_config_hash(params);
  if (key == own_key_) return own_;
  std::lock_guard lock(m_);
  const auto now = std::chrono::steady_clock::now();
  if (auto it = others_.find(key); it != others_.end()) {
    it->second.used = now;
    return it->second.set;
  }
  while (others_.size() >= max_) {
    auto oldest = others_.begin();
    for (auto it = others_.begin(); it != others_.end(); ++it)
      if (it->second.used < oldest->second.used) oldest = it;
    if (log_)
      log_("dropping plant " + plant_hash(oldest->second.set->model().params()) + " (the least recently used of " +
           std::to_string(max_) + ")");
    others_.erase(oldest);
  }
  if (log_) log_("serving plant " + plant_hash(params) + " (configuration " + key + ") for a request");
  auto set = std::make_shared<PlannerSet>(params, std::filesystem::path{}, log_, shooting_, recipe_);
  others_.emplace(key, Entry{set, now});
  std::set<std::string> held = {plant_hash(own_->model().params())};
  for (const auto& [k, e] : others_) held.insert(plant_hash(e.set->model().params()));
  for (const std::string& gone : prune_cache(cache_bytes_, held))
    if (log_) log_("removed plant " + gone + " from the cache on disk (the least recently used; over its bound)");
  return set;
}

std::vector<wire::PlantHeld> Plants::held() const {
  std::vector<wire::PlantHeld> out;
  out.push_back({plant_hash(own_->model().params()), own_->surrogate_progress()});
  std::lock_guard lock(m_);
  for (const auto& [key, e] : others_)
    out.push_back({plant_hash(e.set->model().params()), e.set->surrogate_progress()});
  return out;
}

}  // namespace eyeplant::server
