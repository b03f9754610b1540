// Pretension (000 eq. 28): minimum-norm motor angles that hold an orientation at rest.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "eyeplant/common/rotation.hpp"
#include "eyeplant/integrate/cvode.hpp"
#include "eyeplant/pretension/equilibrium_map.hpp"
#include "eyeplant/sim/simulation.hpp"
#include "plant_helpers.hpp"

using namespace eyeplant;

TEST(Pretension, PrimaryPositionMatchesTheSeedsVerticalAndObliqueMotors) {
  const PretensionSolver solver(test::default_model());
  const Pretension p = solver.solve(Vec3::Zero());
  // 000 Fig. 14: IR 2.01, SR 1.98, IO 1.97, SO 2.02 rad at rest
  EXPECT_NEAR(p.u(IR), 2.01, 0.02);
  EXPECT_NEAR(p.u(SR), 1.98, 0.02);
  EXPECT_NEAR(p.u(IO), 1.97, 0.02);
  EXPECT_NEAR(p.u(SO), 2.02, 0.02);
  // Straight cables: the LR line passes inside the globe (moment arm 29 mm against MR's 40 mm) and the
  // obliques abduct, so MR must pull harder than LR, the reverse of the seeds' MR 1.98 < LR 2.03.
  EXPECT_GT(p.u(MR), p.u(LR));
  EXPECT_NEAR(p.u(MR) + p.u(LR), 4.0, 1e-6);
  EXPECT_LT(p.residual_torque.norm(), 1e-12);
}

TEST(Pretension, SolutionIsFeasibleAndMinimal) {
  const PretensionSolver solver(test::default_model());
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> d(-0.3, 0.3), t(-0.05, 0.05);
  for (int i = 0; i < 30; ++i) {
    const Vec3 r(i % 3 == 0 ? t(rng) : 0.0, d(rng), d(rng));
    const Pretension p = solver.solve(r);
    EXPECT_LT(p.residual_torque.norm(), 1e-9);
    EXPECT_GE(p.tension.minCoeff(), test::default_model().params().ranges.tension_floor - 1e-9);
    for (const auto& [a, b] : kAntagonistPairs) EXPECT_GE(p.u(a) + p.u(b), 4.0 - 1e-9);
    EXPECT_GE(p.u.minCoeff(), 0.0);
    // Minimal: a feasible move along the torque-free, sum-preserving directions cannot lower |u|.
    // Feasible perturbations of the solution are checked by re-solving from a far warm start.
    const Vec6 far = Vec6::Constant(5.0);
    const Pretension q = solver.solve(r, &far);
    EXPECT_NEAR(q.u.squaredNorm(), p.u.squaredNorm(), 1e-7);
  }
}

TEST(Pretension, HeldOrientationStaysPutInThePhysics) {
  PlantParams params = default_plant_params();
  params.integrator.kind = IntegratorKind::Cvode;
  params.integrator.cvode_rtol = 1e-10;
  const PlantModel m(params);
  const PretensionSolver solver(m);
  const Vec3 r = rvec_from_az_el_deg(20.0, -15.0);
  const Pretension p = solver.solve(r);
  CvodeIntegrator cvode(m);
  const Trajectory traj = simulate(cvode, PlantState::at_rest(r), std::vector<Vec6>(500, p.u));
  ASSERT_TRUE(traj.ok());
  EXPECT_LT((traj.samples.back().r - r).norm(), 1e-9);
  EXPECT_EQ(traj.slack_samples, 0);
}

TEST(Pretension, UnholdableOrientationIsAnErrorThatSaysWhy) {
  const PretensionSolver solver(test::default_model());
  auto refusal = [&](const Vec3& r) -> std::string {
    try {
      solver.solve(r);
    } catch (const PretensionError& e) {
      return e.what();
    }
    return "";
  };
  // 53 deg of pure torsion: no combination of taut cables balances it
  EXPECT_NE(refusal(Vec3(0.5, 0.0, 0.0)).find("cannot be held at rest: the elastic torque cannot be balanced"),
            std::string::npos);
  // beyond the configured range
  EXPECT_NE(refusal(Vec3(0.0, 0.0, 1.2)).find("beyond ranges.runaway_angle_deg"), std::string::npos);
  EXPECT_NE(refusal(Vec3(0.0, NAN, 0.0)).find("not finite"), std::string::npos);
}

TEST(Pretension, ThetaRaisesThePairSums) {
  const PretensionSolver low(test::default_model(), {.theta = 2.0}), high(test::default_model(), {.theta = 2.5});
  const Pretension a = low.solve(Vec3::Zero()), b = high.solve(Vec3::Zero());
  for (const auto& [x, y] : kAntagonistPairs) EXPECT_NEAR(b.u(x) + b.u(y), 5.0, 1e-6);
  EXPECT_GT(b.tension.minCoeff(), a.tension.minCoeff());
}

TEST(EquilibriumMap, CoversTheGoalRangeAndWarmStarts) {
  const PretensionSolver solver(test::default_model());
  const EquilibriumMap map = EquilibriumMap::build(solver, 7);
  EXPECT_EQ(map.held(), 49);  // every node of the +-0.3 rad/2 square can be held
  const Vec3 r(0.0, -0.13, 0.21);
  const Pretension cold = solver.solve(r), warm = map.solve(solver, r);
  EXPECT_LT((cold.u - warm.u).norm(), 1e-6);
  EXPECT_LE(warm.evaluations, cold.evaluations);
}

TEST(EquilibriumMap, CacheRoundTripsAndRefusesAnotherPlant) {
  const std::string dir = ::testing::TempDir() + "/eyeplant_eqmap";
  std::filesystem::create_directories(dir);
  setenv("XDG_CACHE_HOME", dir.c_str(), 1);
  const PretensionSolver solver(test::default_model());
  const EquilibriumMap built = EquilibriumMap::cached(solver, 3);
  const EquilibriumMap again = EquilibriumMap::cached(solver, 3);  // from the file
  EXPECT_EQ(again.held(), built.held());
  EXPECT_EQ(*again.nearest(Vec3::Zero()), *built.nearest(Vec3::Zero()));

  const std::string path = dir + "/map.json";
  built.save(path, solver);
  PlantParams other = default_plant_params();
  other.cable_stiffness = 25.0;
  const PlantModel other_model(other);
  const PretensionSolver other_solver(other_model);
  EXPECT_THROW(EquilibriumMap::load(path, other_solver), std::runtime_error);
  std::ofstream(path) << "{\"format\": \"eyeplant-equilibria/1\", \"plant_hash\": ";
  EXPECT_THROW(EquilibriumMap::load(path, solver), std::runtime_error);
}
