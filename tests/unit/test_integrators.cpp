// CVODE is the reference; the fixed-step RK4 fast path must agree with it, and CVODE must converge.
#include <gtest/gtest.h>

#include <random>

#include "eyeplant/integrate/cvode.hpp"
#include "eyeplant/integrate/rk4.hpp"
#include "eyeplant/sim/simulation.hpp"

using namespace eyeplant;

namespace {
// A saccade-like pulse-step on the horizontal and vertical pairs, with a pseudo-random tail.
std::vector<Vec6> pulse_step_commands() {
  std::vector<Vec6> u(400, Vec6::Constant(2.0));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> level(1.0, 3.0);
  for (int k = 20; k < 400; ++k) {
    const bool pulse = k < 60;
    u[k](LR) = pulse ? 3.0 : 2.4;
    u[k](MR) = pulse ? 0.8 : 1.6;
    u[k](SR) = pulse ? 2.8 : 2.3;
    u[k](IR) = pulse ? 1.2 : 1.7;
    if (k >= 250 && k % 50 == 0)
      for (int m = 0; m < kCables; ++m) u[k](m) = level(rng);
    else if (k >= 250)
      u[k] = u[k - 1];
  }
  return u;
}

double max_difference(const Trajectory& a, const Trajectory& b) {
  double worst = 0.0;
  for (std::size_t k = 0; k < a.samples.size(); ++k) worst = std::max(worst, (a.samples[k].r - b.samples[k].r).norm());
  return worst;
}

Trajectory run(PlantParams p, IntegratorKind kind) {
  p.integrator.kind = kind;
  const PlantModel model(p);
  auto integrator = make_integrator(model);
  const std::vector<Vec6> u = pulse_step_commands();
  Trajectory t = simulate(*integrator, PlantState::at_rest(Vec3::Zero()), u);
  EXPECT_TRUE(t.ok()) << t.message;
  EXPECT_EQ(t.samples.size(), u.size() + 1);
  return t;
}
}  // namespace

TEST(Integrators, FastPathAgreesWithCvode) {
  PlantParams p = default_plant_params();
  p.integrator.cvode_rtol = 1e-11;
  p.integrator.cvode_atol = 1e-13;
  const Trajectory ref = run(p, IntegratorKind::Cvode);
  const Trajectory fast = run(p, IntegratorKind::Rk4);
  // the movement is over 5 deg: 1e-6 half-rad is 1e-4 deg
  double travelled = 0.0;
  for (const Sample& s : ref.samples) travelled = std::max(travelled, s.r.norm());
  ASSERT_GT(travelled, 0.05);
  EXPECT_LT(max_difference(ref, fast), 1e-6);
  // a quarter of the RK4 step shrinks the error by far more than 4x (fourth order; the slack kink limits it)
  p.integrator.rk4_substeps = 4 * p.integrator.rk4_substeps;
  const Trajectory finer = run(p, IntegratorKind::Rk4);
  EXPECT_LT(max_difference(ref, finer), max_difference(ref, fast) / 8.0);
}

TEST(Integrators, CvodeConvergesAsToleranceTightens) {
  PlantParams p = default_plant_params();
  p.integrator.cvode_rtol = 1e-12;
  p.integrator.cvode_atol = 1e-14;
  const Trajectory ref = run(p, IntegratorKind::Cvode);
  double previous = 1e9;
  for (double rtol : {1e-4, 1e-6, 1e-8, 1e-10}) {
    p.integrator.cvode_rtol = rtol;
    p.integrator.cvode_atol = rtol * 1e-2;
    const double err = max_difference(ref, run(p, IntegratorKind::Cvode));
    EXPECT_LT(err, previous) << "rtol " << rtol;
    EXPECT_LT(err, 100.0 * rtol) << "rtol " << rtol;
    previous = err;
  }
}

TEST(Integrators, CommandsAreHeldOverEachSample) {
  // A command change at sample k has no effect on the state at sample k, only from k + 1 on.
  const PlantModel model(default_plant_params());
  std::vector<Vec6> a(10, Vec6::Constant(2.0)), b = a;
  b[5](LR) = 3.0;
  Rk4Integrator i1(model), i2(model);
  const Trajectory ta = simulate(i1, PlantState::at_rest(Vec3::Zero()), a);
  const Trajectory tb = simulate(i2, PlantState::at_rest(Vec3::Zero()), b);
  for (int k = 0; k <= 5; ++k) EXPECT_EQ(ta.samples[k].r, tb.samples[k].r) << k;
  EXPECT_NE(ta.samples[6].r, tb.samples[6].r);
  // ... but the tension of sample 5 is reported under its own command
  EXPECT_GT(tb.samples[5].tension(LR), ta.samples[5].tension(LR));
}
