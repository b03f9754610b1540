#include "plant_helpers.hpp"

#include <stdexcept>

#include "eyeplant/common/rotation.hpp"

namespace eyeplant::test {

const PlantModel& default_model() {
  static const PlantModel m(default_plant_params());
  return m;
}

Vec3 elastic_torque(const PlantModel& model, const Vec3& r, const Vec6& u) {
  PlantData d;
  model.eval_cables(quat_from_rvec(r).toRotationMatrix(), u, d);
  return d.elastic_torque;
}

Vec3 rest_orientation(const PlantModel& model, const Vec6& u, const Vec3& r0) {
  Vec3 r = r0;
  for (int it = 0; it < 50; ++it) {
    const Vec3 tau = elastic_torque(model, r, u);
    if (tau.norm() < 1e-13) return r;
    Mat3 jac;
    const double h = 1e-7;
    for (int i = 0; i < 3; ++i) {
      Vec3 dr = Vec3::Zero();
      dr(i) = h;
      jac.col(i) = (elastic_torque(model, r + dr, u) - elastic_torque(model, r - dr, u)) / (2 * h);
    }
    r -= jac.partialPivLu().solve(tau);
  }
  if (elastic_torque(model, r, u).norm() > 1e-10) throw std::runtime_error("rest_orientation: Newton did not converge");
  return r;
}

}  // namespace eyeplant::test
