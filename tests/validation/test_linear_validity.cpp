// 000 Table I: the largest orientation perturbation for which the linearized plant stays within 5 %.
#include <gtest/gtest.h>

#include <cstdio>

#include "eyeplant/common/rotation.hpp"
#include "eyeplant/linearize/validity.hpp"
#include "eyeplant/pretension/pretension.hpp"

using namespace eyeplant;

namespace {
LinearValidity measure(const Vec3& r) {
  const PlantModel model(default_plant_params());
  const PretensionSolver solver(model);
  Equilibrium eq;
  eq.eye_in_head = quat_from_rvec(r);
  eq.u = solver.solve(r).u;
  return linear_validity(model, eq, 200);
}
}  // namespace

TEST(LinearValidity, PerturbationRangeAtPrimaryAndAtThirtyDegrees) {
  const LinearValidity primary = measure(Vec3::Zero());
  const LinearValidity eccentric = measure(rvec_from_az_el_deg(30.0, 0.0));
  std::printf("[ figure ] 5 %% validity of the linearization over %d directions (median / p10 / min, deg):\n",
              primary.directions);
  std::printf("[ figure ]   at primary position: %.2f / %.2f / %.2f   (000 Table I: 7.85)\n", primary.median_deg,
              primary.p10_deg, primary.min_deg);
  std::printf("[ figure ]   at 30 deg azimuth:   %.2f / %.2f / %.2f   (000 Table I: 5.89)\n", eccentric.median_deg,
              eccentric.p10_deg, eccentric.min_deg);
  // The linearization is tangent (valid for small perturbations in every direction) and fails somewhere below 45 deg.
  EXPECT_GT(primary.min_deg, 0.5);
  EXPECT_GT(eccentric.min_deg, 0.5);
  EXPECT_LT(primary.median_deg, 45.0);
}
