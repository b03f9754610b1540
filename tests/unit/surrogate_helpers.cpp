#include "surrogate_helpers.hpp"

#include <filesystem>

#include "eyeplant/plant/cache.hpp"
#include "eyeplant/plant/plant_config.hpp"
#include "eyeplant/surrogate/narx_file.hpp"
#include "eyeplant/surrogate/training.hpp"

namespace eyeplant::test {

const NarxModel& small_surrogate(const PlantModel& model) {
  // trained once for the whole suite (every test runs in a process of its own) and kept in the tests' cache
  static const NarxModel net = [&] {
    const std::string hash = plant_hash(model.params());
    const std::filesystem::path file = plant_cache_dir(model.params()) / "small-test-surrogate-r1.json";
    if (std::filesystem::exists(file)) return load_narx(file, hash);
    TrainingDataOptions d;
    d.samples_ms = 6.3e4;
    NarxTrainingOptions o;
    o.hidden = 20;
    o.one_step_evaluations = 200;
    o.free_run_evaluations = 80;
    o.windows = 1000;
    NarxModel trained = train_narx(generate_training_data(model, d), o, hash);
    save_narx(file, trained);
    return trained;
  }();
  return net;
}

}  // namespace eyeplant::test
