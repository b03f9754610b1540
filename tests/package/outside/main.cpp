// Holds the seeds' eye at rest for 100 ms at its pretension and prints where it ended (it must stay put).
#include <cstdio>

#include "eyeplant/common/version.hpp"
#include "eyeplant/plant/plant_config.hpp"
#include "eyeplant/pretension/pretension.hpp"
#include "eyeplant/sim/simulation.hpp"

int main() {
  const eyeplant::PlantModel model(eyeplant::default_plant_params());
  const eyeplant::Pretension p = eyeplant::PretensionSolver(model).solve(eyeplant::Vec3(0.0, 0.05, -0.1));
  auto integrator = eyeplant::make_integrator(model);
  const std::vector<eyeplant::Vec6> u(100, p.u);
  const eyeplant::Trajectory t = eyeplant::simulate(*integrator, eyeplant::PlantState::at_rest(p.rvec), u);
  const eyeplant::Vec3 drift = t.samples.back().r - p.rvec;
  std::printf("eyeplant %s, plant %s: %zu samples, drift %.3g half-rad\n", eyeplant::kVersion,
              eyeplant::plant_hash(model.params()).c_str(), t.samples.size(), drift.norm());
  return t.ok() && drift.norm() < 1e-6 ? 0 : 1;
}
