#include "eyeplant/surrogate/physics_check.hpp"

#include "eyeplant/surrogate/evaluation.hpp"
#include "eyeplant/surrogate/training_data.hpp"

namespace eyeplant {

PhysicsCheck check_against_physics(const PlantModel& model, const NarxModel& surrogate,
                                   std::optional<double> claimed_deg) {
  TrainingDataOptions o;
  o.samples_ms = o.episode_ms;  // one episode, as long as the recipes' test episodes
  o.seed = 0x5eed;              // the recipes' data and test seeds are small integers
  o.threads = 1;
  const TrainingData data = generate_training_data(model, o);
  PhysicsCheck c;
  c.simulated_ms = data.kept_ms;
  c.free_run_rms_deg = data.episodes.empty() ? 0.0 : evaluate_narx(surrogate, data).free_run_rms_deg;
  c.bound_deg = claimed_deg ? 2.0 * *claimed_deg + 0.25 : 3.0;
  return c;
}

}  // namespace eyeplant
