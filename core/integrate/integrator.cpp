#include "eyeplant/integrate/integrator.hpp"

#include "eyeplant/integrate/cvode.hpp"
#include "eyeplant/integrate/rk4.hpp"

namespace eyeplant {

std::unique_ptr<Integrator> make_integrator(const PlantModel& model, IntegratorKind kind) {
  if (kind == IntegratorKind::Cvode) return std::make_unique<CvodeIntegrator>(model);
  return std::make_unique<Rk4Integrator>(model);
}

std::unique_ptr<Integrator> make_integrator(const PlantModel& model) {
  return make_integrator(model, model.params().integrator.kind);
}

}  // namespace eyeplant
