#include "eyeplant/surrogate/default_surrogate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <optional>
#include <stdexcept>

#include "eyeplant/common/file_lock.hpp"
#include "eyeplant/plant/cache.hpp"
#include "eyeplant/plant/plant_config.hpp"
#include "eyeplant/surrogate/narx_file.hpp"
#include "eyeplant/surrogate/physics_check.hpp"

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

SurrogateRecipe SurrogateRecipe::quick_recipe() {
  SurrogateRecipe r = default_recipe();
  r.name = "quick";
  r.version = "r1";
  r.data.samples_ms = 4.2e4;
  r.training.hidden = 16;
  r.training.one_step_evaluations = 200;
  r.training.free_run_evaluations = 60;
  r.training.windows = 1000;
  r.test.samples_ms = 2.1e4;
  return r;
}

SurrogateRecipe SurrogateRecipe::named(const std::string& name) {
  if (name == "default") return default_recipe();
  if (name == "quick") return quick_recipe();
  throw std::invalid_argument("unknown surrogate recipe '" + name + "' (known: default, quick)");
}

// The recipe's name and version are part of the file's, so a changed recipe never reuses an older cached model.
std::filesystem::path cached_surrogate_path(const PlantParams& params, const SurrogateRecipe& recipe) {
  return plant_cache_dir(params) / ("narx-" + recipe.name + "-" + recipe.version + ".json");
}

std::filesystem::path default_surrogate_path(const PlantParams& params) { return cached_surrogate_path(params); }

nlohmann::json evaluation_to_json(const NarxEvaluation& e) {
  static const char* names[6] = {"r_x", "r_y", "r_z", "w_x", "w_y", "w_z"};
  nlohmann::json j;
  for (int i = 0; i < 6; ++i) {
    j["one_step"][names[i]] = {{"rmse", e.one_step[i].rmse}, {"r2", e.one_step[i].r2}};
    j["free_run"][names[i]] = {{"rmse", e.free_run[i].rmse}, {"r2", e.free_run[i].r2}};
  }
  j["steps"] = e.steps;
  j["worst_region"] = {
      {"region", e.worst_region}, {"rmse_deg", e.worst_region_rmse_deg}, {"samples", e.worst_region_samples}};
  return j;
}

TrainedSurrogate train_surrogate(const PlantModel& model, const SurrogateRecipe& recipe,
                                 const std::filesystem::path& path, const SurrogateLog& log,
                                 const SurrogateFraction& fraction) {
  auto say = [&](const std::string& s) {
    if (log) log(s);
  };
  auto done = [&](double f) {
    if (fraction) fraction(f);
  };
  TrainedSurrogate out;
  say("generating " + std::to_string(static_cast<long>(recipe.data.samples_ms)) + " ms of pseudo-random command data");
  // the share of the time each stage takes, roughly: data 10 %, one-step fit 60 %, free-run fit 30 %
  const TrainingData data =
      generate_training_data(model, recipe.data, [&](int d, int n) { done(0.1 * d / std::max(1, n)); });
  out.runaway_episodes = data.runaway_episodes;
  out.generation_seconds = data.seconds;
  if (data.runaway_episodes > 0)
    say(std::to_string(data.runaway_episodes) +
        " episode(s) left the configured range and were dropped (not trained on)");
  const TrainingData test = generate_training_data(model, recipe.test);
  char buf[160];
  const double one = std::max(1, recipe.training.one_step_evaluations),
               free = std::max(1, recipe.training.free_run_evaluations);
  out.model = train_narx(
      data, recipe.training, plant_hash(model.params()),
      [&](const std::string& stage, int evaluation, double loss) {
        std::snprintf(buf, sizeof buf, "training (%s): evaluation %d, loss %.3e", stage.c_str(), evaluation, loss);
        say(buf);
        done(stage == "one-step" ? 0.1 + 0.6 * std::min(1.0, evaluation / one)
                                 : 0.7 + 0.3 * std::min(1.0, evaluation / free));
      },
      &out.report);
  out.evaluation = evaluate_narx(out.model, test);
  const nlohmann::json info = {{"data",
                                {{"samples_ms", recipe.data.samples_ms},
                                 {"kept_ms", data.kept_ms},
                                 {"seed", recipe.data.seed},
                                 {"runaway_episodes", data.runaway_episodes},
                                 {"episode_ms", recipe.data.episode_ms},
                                 {"levels_rad", {model.params().ranges.motor_min, model.params().ranges.motor_max}},
                                 {"hold_ms", {recipe.data.hold_min_ms, recipe.data.hold_max_ms}}}},
                               {"training",
                                {{"one_step_evaluations", recipe.training.one_step_evaluations},
                                 {"free_run_evaluations", recipe.training.free_run_evaluations},
                                 {"window_steps", recipe.training.window_steps},
                                 {"windows", recipe.training.windows},
                                 {"seconds", out.report.seconds},
                                 {"one_step_loss", out.report.one_step_loss},
                                 {"free_run_loss", out.report.free_run_loss}}},
                               {"test", {{"samples_ms", recipe.test.samples_ms}, {"seed", recipe.test.seed}}},
                               {"evaluation", evaluation_to_json(out.evaluation)}};
  if (!path.empty()) save_narx(path, out.model, info, recipe.name + "-" + recipe.version);
  done(1.0);
  return out;
}

namespace {
// The free-run orientation error (deg, RMS) a file's info claims on its test data, from its r components.
std::optional<double> claimed_free_run_deg(const nlohmann::json& info) {
  if (!info.is_object() || !info.contains("evaluation") || !info["evaluation"].is_object()) return std::nullopt;
  const nlohmann::json& f = info["evaluation"];
  if (!f.contains("free_run") || !f["free_run"].is_object()) return std::nullopt;
  double se = 0.0;
  for (const char* c : {"r_x", "r_y", "r_z"}) {
    if (!f["free_run"].contains(c) || !f["free_run"][c].is_object()) return std::nullopt;
    const nlohmann::json& x = f["free_run"][c];
    if (!x.contains("rmse") || !x["rmse"].is_number()) return std::nullopt;
    se += x["rmse"].get<double>() * x["rmse"].get<double>();
  }
  return 2.0 * std::sqrt(se) * kDegPerRad;  // as evaluate_narx's free_run_rms_deg: 2 |delta r| in degrees
}

// Throws what is wrong when `m` does not model the plant as its file claims (surrogate/physics_check.hpp).
void check_models(const PlantModel& model, const NarxModel& m, const nlohmann::json& info, const std::string& what) {
  const PhysicsCheck c = check_against_physics(model, m, claimed_free_run_deg(info));
  if (c.passed()) return;
  char said[240];
  std::snprintf(said, sizeof said,
                "its free run is %.2f deg RMS off %.0f s of the physics, more than the %.2f deg "
                "its own evaluation allows",
                c.free_run_rms_deg, c.simulated_ms / 1000.0, c.bound_deg);
  throw std::runtime_error(what + " does not model this plant: " + said);
}

// The cached file when it is sound (its checksum, plant and recipe, and a free run against the physics), else empty.
// `aside`: a file that fails is moved aside with a warning, to be trained again (only under the training lock: a file
// another process is writing is renamed into place whole, never seen half-written, but must not be moved while it is
// checked).
std::optional<NarxModel> load_cached(const PlantModel& model, const std::filesystem::path& cached,
                                     const std::string& hash, const SurrogateRecipe& recipe, const SurrogateLog& log,
                                     bool aside) {
  if (!std::filesystem::exists(cached)) return std::nullopt;
  try {
    nlohmann::json info;
    NarxModel m = load_narx(cached, hash, &info, recipe.name + "-" + recipe.version);
    check_models(model, m, info, "the cached surrogate '" + cached.string() + "'");
    return m;
  } catch (const std::exception& e) {
    if (!aside) return std::nullopt;
    std::filesystem::path moved;
    for (int i = 0; moved.empty() || std::filesystem::exists(moved); ++i) {  // never over an earlier one
      std::string name = cached.string() + ".bad-" + std::to_string(std::time(nullptr));
      if (i > 0) name.append("-").append(std::to_string(i));
      moved = name;
    }
    std::error_code ec;
    std::filesystem::rename(cached, moved, ec);
    if (log)
      log("warning: " + std::string(e.what()) + "; moved aside to " + moved.string() +
          (ec ? " (failed: " + ec.message() + ")" : "") + ", and trained again");
    if (ec)
      throw std::runtime_error("the cached surrogate '" + cached.string() +
                               "' is unusable and could not be moved aside: " + ec.message());
    return std::nullopt;
  }
}
}  // namespace

NarxModel load_or_train_surrogate(const PlantModel& model, const std::filesystem::path& path, const SurrogateLog& log,
                                  const SurrogateRecipe& recipe, const SurrogateFraction& fraction) {
  const std::string hash = plant_hash(model.params());
  if (!path.empty()) {  // the user's file: a bad one is refused with the sentence
    nlohmann::json info;
    NarxModel m = load_narx(path, hash, &info);
    if (info.is_object() &&
        info.value("trained_on", "") == "recording") {  // a robot's: it models the robot, not this physics
      if (log) log("the surrogate " + path.string() + " was learnt from a recording: not checked against the physics");
    } else {
      check_models(model, m, info, "the surrogate '" + path.string() + "'");
    }
    return m;
  }
  const std::filesystem::path cached = cached_surrogate_path(model.params(), recipe);
  if (std::optional<NarxModel> m = load_cached(model, cached, hash, recipe, log, false)) return std::move(*m);
  // one training per machine: whoever holds the lock trains, the others wait and then load what it wrote
  const FileLock lock(cached.string() + ".lock", [&] {
    if (log)
      log("another process is training the surrogate of plant " + hash + "; waiting for it (" + cached.string() +
          ".lock)");
  });
  if (std::optional<NarxModel> m = load_cached(model, cached, hash, recipe, log, true)) return std::move(*m);
  if (log)
    log("no surrogate for plant " + hash + " yet: training the " + recipe.name + " one (once; cached at " +
        cached.string() + ")");
  return train_surrogate(model, recipe, cached, log, fraction).model;
}

}  // namespace eyeplant
