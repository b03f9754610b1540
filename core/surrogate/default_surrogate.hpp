// The default surrogate of a plant: kept in the cache under the plant's hash
// ($XDG_CACHE_HOME/eyeplant/<hash>/narx-default-r2.json, else ~/.cache/...), trained on first use when absent.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "plant/plant_model.hpp"
#include "surrogate/evaluation.hpp"
#include "surrogate/narx.hpp"
#include "surrogate/training.hpp"

namespace eyeplant {

// The recipe of the default surrogate (README "NARX surrogate").
struct SurrogateRecipe {
  TrainingDataOptions data;
  NarxTrainingOptions training;
  TrainingDataOptions test;  // held-out data for the scores stored in the file
  static SurrogateRecipe default_recipe();
};

std::filesystem::path default_surrogate_path(const PlantParams& params);

struct TrainedSurrogate {
  NarxModel model;
  NarxEvaluation evaluation;
  NarxTrainingReport report;
  int runaway_episodes = 0;
  double generation_seconds = 0.0;
};

using SurrogateLog = std::function<void(const std::string&)>;

// Generates the data, trains, evaluates on held-out data, writes `path` (with the scores in its info).
TrainedSurrogate train_surrogate(const PlantModel& model, const SurrogateRecipe& recipe, const std::filesystem::path& path,
                                 const SurrogateLog& log = {});

// The file at `path`, or (empty path) the default one, trained and cached when absent.
NarxModel load_or_train_surrogate(const PlantModel& model, const std::filesystem::path& path = {}, const SurrogateLog& log = {});

nlohmann::json evaluation_to_json(const NarxEvaluation& e);

}  // namespace eyeplant
