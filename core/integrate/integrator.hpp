// Advances the plant over one sample with the commands held constant (zero-order hold, 000: 1 ms).
// An integrator is a per-thread workspace over a shared, immutable PlantModel.
#pragma once

#include <memory>

#include "eyeplant/plant/plant_model.hpp"

namespace eyeplant {

class Integrator {
 public:
  virtual ~Integrator() = default;
  // One sample of params().integrator.sample_time; u and tau_head are held over it. The quaternions
  // are renormalized at the end of the sample. Throws std::runtime_error if the integration fails.
  virtual void advance(PlantState& s, const Vec6& u, const Vec3& tau_head) = 0;
  virtual const PlantModel& model() const = 0;
  // Right-hand-side evaluations so far (for benchmarks).
  virtual long rhs_evaluations() const = 0;
};

// The integrator the configuration names, or the one asked for.
std::unique_ptr<Integrator> make_integrator(const PlantModel& model);
std::unique_ptr<Integrator> make_integrator(const PlantModel& model, IntegratorKind kind);

}  // namespace eyeplant
