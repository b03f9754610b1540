#include "surrogate/default_surrogate.hpp"

#include <cstdio>

#include "plant/cache.hpp"
#include "plant/plant_config.hpp"
#include "surrogate/narx_file.hpp"

namespace eyeplant {

SurrogateRecipe SurrogateRecipe::default_recipe() {
  SurrogateRecipe r;
  r.data.samples_ms = 4.2e5;  // 20 episodes of 21 s
  r.data.seed = 1;
  r.training.hidden = 55;
  r.training.one_step_evaluations = 400;
  r.training.free_run_evaluations = 200;
  r.test.samples_ms = 1.47e5;  // 7 held-out episodes, another seed
  r.test.seed = 1000;
  return r;
}

// The recipe's version is part of the name, so a changed recipe never reuses an older cached model.
std::filesystem::path default_surrogate_path(const PlantParams& params) { return plant_cache_dir(params) / "narx-default-r2.json"; }

nlohmann::json evaluation_to_json(const NarxEvaluation& e) {
  static const char* names[6] = {"r_x", "r_y", "r_z", "w_x", "w_y", "w_z"};
  nlohmann::json j;
  for (int i = 0; i < 6; ++i) {
    j["one_step"][names[i]] = {{"rmse", e.one_step[i].rmse}, {"r2", e.one_step[i].r2}};
    j["free_run"][names[i]] = {{"rmse", e.free_run[i].rmse}, {"r2", e.free_run[i].r2}};
  }
  j["steps"] = e.steps;
  j["worst_region"] = {{"region", e.worst_region}, {"rmse_deg", e.worst_region_rmse_deg}, {"samples", e.worst_region_samples}};
  return j;
}

TrainedSurrogate train_surrogate(const PlantModel& model, const SurrogateRecipe& recipe, const std::filesystem::path& path,
                                 const SurrogateLog& log) {
  auto say = [&](const std::string& s) {
    if (log) log(s);
  };
  TrainedSurrogate out;
  say("generating " + std::to_string(static_cast<long>(recipe.data.samples_ms)) + " ms of pseudo-random command data");
  const TrainingData data = generate_training_data(model, recipe.data);
  out.runaway_episodes = data.runaway_episodes;
  out.generation_seconds = data.seconds;
  if (data.runaway_episodes > 0)
    say(std::to_string(data.runaway_episodes) + " episode(s) left the configured range and were dropped (not trained on)");
  const TrainingData test = generate_training_data(model, recipe.test);
  char buf[160];
  out.model = train_narx(data, recipe.training, plant_hash(model.params()),
                         [&](const std::string& stage, int evaluation, double loss) {
                           std::snprintf(buf, sizeof buf, "training (%s): evaluation %d, loss %.3e", stage.c_str(), evaluation, loss);
                           say(buf);
                         },
                         &out.report);
  out.evaluation = evaluate_narx(out.model, test);
  const nlohmann::json info = {
      {"data", {{"samples_ms", recipe.data.samples_ms}, {"kept_ms", data.kept_ms}, {"seed", recipe.data.seed},
                {"runaway_episodes", data.runaway_episodes}, {"episode_ms", recipe.data.episode_ms},
                {"levels_rad", {model.params().ranges.motor_min, model.params().ranges.motor_max}},
                {"hold_ms", {recipe.data.hold_min_ms, recipe.data.hold_max_ms}}}},
      {"training", {{"one_step_evaluations", recipe.training.one_step_evaluations},
                    {"free_run_evaluations", recipe.training.free_run_evaluations},
                    {"window_steps", recipe.training.window_steps}, {"windows", recipe.training.windows},
                    {"seconds", out.report.seconds}, {"one_step_loss", out.report.one_step_loss},
                    {"free_run_loss", out.report.free_run_loss}}},
      {"test", {{"samples_ms", recipe.test.samples_ms}, {"seed", recipe.test.seed}}},
      {"evaluation", evaluation_to_json(out.evaluation)}};
  if (!path.empty()) save_narx(path, out.model, info);
  return out;
}

NarxModel load_or_train_surrogate(const PlantModel& model, const std::filesystem::path& path, const SurrogateLog& log) {
  const std::string hash = plant_hash(model.params());
  if (!path.empty()) return load_narx(path, hash);
  const std::filesystem::path def = default_surrogate_path(model.params());
  if (std::filesystem::exists(def)) return load_narx(def, hash);
  if (log) log("no surrogate for plant " + hash + " yet: training the default one (once; cached at " + def.string() + ")");
  return train_surrogate(model, SurrogateRecipe::default_recipe(), def, log).model;
}

}  // namespace eyeplant
