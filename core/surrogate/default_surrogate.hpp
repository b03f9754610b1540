// The cached surrogate of a plant: kept under the plant's hash
// ($XDG_CACHE_HOME/eyeplant/<hash>/narx-<recipe>-<version>.json, else ~/.cache/...) where every command and server of
// the machine finds it, trained on first use when absent, once per machine: a process that finds another training it
// waits for that one (a lock file beside it).
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "eyeplant/plant/plant_model.hpp"
#include "eyeplant/surrogate/evaluation.hpp"
#include "eyeplant/surrogate/narx.hpp"
#include "eyeplant/surrogate/training.hpp"

namespace eyeplant {

// A recipe of a surrogate (docs/model.md "NARX surrogate"), named: its name and version are part of the cached file's.
struct SurrogateRecipe {
  std::string name = "default", version = "r2";
  TrainingDataOptions data;
  NarxTrainingOptions training;
  TrainingDataOptions test;  // held-out data for the scores stored in the file
  static SurrogateRecipe default_recipe();
  // Small and fast (42 s of data, 16 hidden units, seconds to train): for tests and demos.
  static SurrogateRecipe quick_recipe();
  // "default" or "quick"; throws std::invalid_argument naming them for another.
  static SurrogateRecipe named(const std::string& name);
};

// Where the recipe's surrogate of the plant is cached.
std::filesystem::path cached_surrogate_path(const PlantParams& params,
                                            const SurrogateRecipe& recipe = SurrogateRecipe::default_recipe());
std::filesystem::path default_surrogate_path(const PlantParams& params);

struct TrainedSurrogate {
  NarxModel model;
  NarxEvaluation evaluation;
  NarxTrainingReport report;
  int runaway_episodes = 0;
  double generation_seconds = 0.0;
};

using SurrogateLog = std::function<void(const std::string&)>;
// How far a training has come, 0..1.
using SurrogateFraction = std::function<void(double)>;

// Generates the data, trains, evaluates on held-out data, writes `path` (with the scores in its info).
TrainedSurrogate train_surrogate(const PlantModel& model, const SurrogateRecipe& recipe,
                                 const std::filesystem::path& path, const SurrogateLog& log = {},
                                 const SurrogateFraction& fraction = {});

// The file at `path` (refused with a sentence when unusable), or (empty path) the recipe's cached one, trained and
// cached when absent; a cached file that fails its checksum, plant or recipe, or is truncated or not JSON, is moved
// aside (<file>.bad-<time>, with a warning in the log) and trained again, never loaded.
NarxModel load_or_train_surrogate(const PlantModel& model, const std::filesystem::path& path = {},
                                  const SurrogateLog& log = {},
                                  const SurrogateRecipe& recipe = SurrogateRecipe::default_recipe(),
                                  const SurrogateFraction& fraction = {});

nlohmann::json evaluation_to_json(const NarxEvaluation& e);

}  // namespace eyeplant
