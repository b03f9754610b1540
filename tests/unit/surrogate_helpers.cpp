#include "surrogate_helpers.hpp"

#include "plant/plant_config.hpp"
#include "surrogate/training.hpp"

namespace eyeplant::test {

const NarxModel& small_surrogate(const PlantModel& model) {
  static const NarxModel net = [&] {
    TrainingDataOptions d;
    d.samples_ms = 6.3e4;
    NarxTrainingOptions o;
    o.hidden = 20;
    o.one_step_evaluations = 200;
    o.free_run_evaluations = 80;
    o.windows = 1000;
    return train_narx(generate_training_data(model, d), o, plant_hash(model.params()));
  }();
  return net;
}

}  // namespace eyeplant::test
