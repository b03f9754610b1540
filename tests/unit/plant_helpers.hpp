// Helpers shared by the plant tests: rest orientations found independently of any integrator.
#pragma once

#include "eyeplant/plant/plant_model.hpp"

namespace eyeplant::test {

// The seeds' plant, built once per test process.
const PlantModel& default_model();

// Eye orientation (rotation vector) at which the elastic torque of constant commands u vanishes,
// found by Newton's method on the torque with a central-difference Jacobian, from guess r0.
Vec3 rest_orientation(const PlantModel& model, const Vec6& u, const Vec3& r0 = Vec3::Zero());

// The elastic torque (head frame) at rotation vector r under u.
Vec3 elastic_torque(const PlantModel& model, const Vec3& r, const Vec6& u);

}  // namespace eyeplant::test
