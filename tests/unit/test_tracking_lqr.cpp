// Feedback along a plan (linearize/tracking_lqr.hpp): the Riccati gains against an independent batch least-squares
// solve of the same finite-horizon problem, the local linearization along a moving state against one sample of the
// nonlinear plant, and the gains on a plant that differs from the model; the seeded plant perturbation
// (plant/plant_perturbation.hpp).
#include <gtest/gtest.h>

#include <random>

#include "eyeplant/linearize/tracking_lqr.hpp"
#include "eyeplant/plant/plant_perturbation.hpp"
#include "eyeplant/pretension/pretension.hpp"
#include "eyeplant/sim/simulation.hpp"

using namespace eyeplant;

namespace {
Eigen::MatrixXd random_matrix(std::mt19937& rng, Eigen::Index r, Eigen::Index c) {
  std::normal_distribution<double> g;
  Eigen::MatrixXd m(r, c);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = g(rng);
  return m;
}

// The optimal u_k.. u_{N-1} of min sum_j x_j'Q x_j + u_j'R u_j + x_N'Q_N x_N from x_k as one least-squares problem:
// x = S x_k + T U, U* = -(T' Qbar T + Rbar)^-1 T' Qbar S x_k, so the first block row of that map is K_k.
Eigen::MatrixXd batch_gain(const std::vector<LinearPlant>& steps, std::size_t k, const Eigen::MatrixXd& q,
                           const Eigen::MatrixXd& r, const Eigen::MatrixXd& qn) {
  const Eigen::Index n = q.rows(), m = r.rows();
  const Eigen::Index h = static_cast<Eigen::Index>(steps.size() - k);
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(n * (h + 1), n), t = Eigen::MatrixXd::Zero(n * (h + 1), m * h);
  s.topRows(n) = Eigen::MatrixXd::Identity(n, n);
  for (Eigen::Index j = 0; j < h; ++j) {
    const LinearPlant& st = steps[k + static_cast<std::size_t>(j)];
    s.middleRows((j + 1) * n, n) = st.A * s.middleRows(j * n, n);
    t.middleRows((j + 1) * n, n) = st.A * t.middleRows(j * n, n);
    t.block((j + 1) * n, j * m, n, m) += st.B;
  }
  Eigen::MatrixXd qbar = Eigen::MatrixXd::Zero(n * (h + 1), n * (h + 1)), rbar = Eigen::MatrixXd::Zero(m * h, m * h);
  for (Eigen::Index j = 0; j <= h; ++j) qbar.block(j * n, j * n, n, n) = j == h ? qn : q;
  for (Eigen::Index j = 0; j < h; ++j) rbar.block(j * m, j * m, m, m) = r;
  const Eigen::MatrixXd map = (t.transpose() * qbar * t + rbar).ldlt().solve(t.transpose() * qbar * s);
  return map.topRows(m);
}

// A plan-like run: from rest at primary position, the pretension of `goal` held (an overdamped step), on the model.
struct PlanRun {
  std::vector<TrackedState> states;
  std::vector<Vec6> commands;
};
PlanRun step_run(const PlantModel& model, const Vec3& goal, int ms) {
  PlanRun run;
  run.commands.assign(static_cast<std::size_t>(ms), PretensionSolver(model).solve(goal).u);
  auto integrator = make_integrator(model);
  for (const Sample& s : simulate(*integrator, PlantState::at_rest(Vec3::Zero()), run.commands).samples)
    run.states.push_back({s.r, s.omega});
  return run;
}
}  // namespace

TEST(TrackingLqr, RiccatiGainsMatchABatchLeastSquaresSolveOnATimeVaryingSystem) {
  std::mt19937 rng(7);
  const int n = 3, m = 2, horizon = 12;
  std::vector<LinearPlant> steps;
  for (int k = 0; k < horizon; ++k) steps.push_back({random_matrix(rng, n, n) * 0.6, random_matrix(rng, n, m)});
  const Eigen::MatrixXd lq = random_matrix(rng, n, n), lr = random_matrix(rng, m, m);
  const Eigen::MatrixXd q = lq * lq.transpose(), r = lr * lr.transpose() + 0.1 * Eigen::MatrixXd::Identity(m, m);
  const Eigen::MatrixXd qn = 3.0 * q;
  const std::vector<Eigen::MatrixXd> k = finite_horizon_lqr(steps, q, r, qn);
  ASSERT_EQ(k.size(), steps.size());
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const Eigen::MatrixXd b = batch_gain(steps, i, q, r, qn);
    EXPECT_LT((k[i] - b).norm(), 1e-8 * (1.0 + b.norm())) << "step " << i;
  }
  EXPECT_THROW(finite_horizon_lqr(steps, q, -r, qn), std::invalid_argument);
  EXPECT_THROW(finite_horizon_lqr(steps, q, Eigen::MatrixXd::Identity(3, 3), qn), std::invalid_argument);
}

// The discrete linearization at a moving state predicts the nonlinear plant's next local error within a percent
// (the zero-order hold of the frozen Jacobians; the error is second order in the sample).
TEST(TrackingLqr, StepLinearizationAlongAMovingStatePredictsOneSampleOfThePlant) {
  const PlantModel model(default_plant_params());
  const PlanRun run = step_run(model, rvec_from_az_el_deg(10.0, 5.0), 30);
  auto integrator = make_integrator(model);
  const double dt = model.params().integrator.sample_time;
  for (std::size_t k : {std::size_t{3}, std::size_t{12}, std::size_t{25}}) {
    ASSERT_GT(run.states[k].w.norm(), 0.05) << "a moving state";
    const LinearPlant d = tracking_step(model, run.states[k], run.commands[k], dt);
    std::mt19937 rng(static_cast<unsigned>(k));
    Vec6 dx = random_matrix(rng, 6, 1);
    dx.head<3>() *= 1e-5;
    dx.tail<3>() *= 1e-3;
    const Vec6 du = random_matrix(rng, 6, 1) * 1e-4;
    // the perturbed state: R = R_bar exp(eta^), w_body = w_bar_body + dw
    PlantState bar = PlantState::at_rest(run.states[k].r);
    bar.eye_omega_body = bar.eye_in_head.toRotationMatrix().transpose() * run.states[k].w;
    PlantState s = bar;
    s.eye_in_head = (bar.eye_in_head * exp_map(dx.head<3>())).normalized();
    s.eye_omega_body += dx.tail<3>();
    integrator->advance(bar, run.commands[k], Vec3::Zero());
    integrator->advance(s, run.commands[k] + du, Vec3::Zero());
    const TrackingError next =
        tracking_error({bar.eye_rvec(), bar.eye_omega_head()}, {s.eye_rvec(), s.eye_omega_head()});
    const Vec6 predicted = d.A * dx + d.B * du;
    for (int i : {0, 3}) {
      const double scale = next.segment<3>(i).norm();
      EXPECT_LT((predicted - next).segment<3>(i).norm(), 1e-2 * scale) << "sample " << k << " block " << i;
    }
  }
}

// On a plant 5 % stiffer and with other damping and inertia, the plan's commands corrected by the gains track the
// planned run closer than the commands alone (here in-process, on the plant's own state: no latency, no noise).
TEST(TrackingLqr, GainsAlongAPlanTrackItOnAPlantThatDiffersFromTheModel) {
  const PlantModel model(default_plant_params());
  const PlanRun run = step_run(model, rvec_from_az_el_deg(12.0, -6.0), 250);
  const std::vector<TrackingGain> k = tracking_gains(model, run.states, run.commands);
  PlantParams other = model.params();
  other.cable_stiffness *= 1.05;
  other.damping *= 0.95;
  other.inertia *= 1.04;
  const PlantModel robot(other);
  auto end_error = [&](bool feedback) {
    auto integrator = make_integrator(robot);
    PlantState s = PlantState::at_rest(Vec3::Zero());
    double worst = 0.0;
    for (std::size_t i = 0; i < run.commands.size(); ++i) {
      const TrackingError dx = tracking_error(run.states[i], {s.eye_rvec(), s.eye_omega_head()});
      worst = std::max(worst, dx.head<3>().norm());
      integrator->advance(s, feedback ? Vec6(run.commands[i] - k[i] * dx) : run.commands[i], Vec3::Zero());
    }
    return std::pair{tracking_error(run.states.back(), {s.eye_rvec(), s.eye_omega_head()}).head<3>().norm(), worst};
  };
  const auto [open_end, open_worst] = end_error(false);
  const auto [closed_end, closed_worst] = end_error(true);
  std::printf("end off the plan: open loop %.4f deg, with the gains %.4f deg (largest %.4f, %.4f deg)\n",
              open_end * kDegPerRad, closed_end * kDegPerRad, open_worst * kDegPerRad, closed_worst * kDegPerRad);
  EXPECT_GT(open_end * kDegPerRad, 0.05);
  EXPECT_LT(closed_end, 0.5 * open_end);
  EXPECT_LT(closed_worst, open_worst);
}

TEST(TrackingLqr, BadPlansAndWeightsAreRefusedWithASentence) {
  const PlantModel model(default_plant_params());
  PlanRun run = step_run(model, Vec3(0.0, 0.05, 0.0), 20);
  TrackingWeights w;
  w.command = 0.0;
  EXPECT_THROW(tracking_gains(model, run.states, run.commands, w), std::invalid_argument);
  EXPECT_THROW(tracking_gains(model, {run.states.begin(), run.states.end() - 1}, run.commands), std::invalid_argument);
  run.commands[5](2) = std::nan("");
  EXPECT_THROW(tracking_gains(model, run.states, run.commands), std::invalid_argument);
  PlantParams head = default_plant_params();
  head.head.enabled = true;
  EXPECT_THROW(tracking_gains(PlantModel(head), run.states, run.commands), std::invalid_argument);
}

TEST(PlantPerturbation, TheSameSeedDrawsTheSamePlantWithinTheSpreadAndBadSpreadsAreRefused) {
  const PlantParams p = default_plant_params();
  PlantPerturbation pert;
  pert.seed = 11;
  const PlantParams a = perturbed_plant(p, pert), b = perturbed_plant(p, pert);
  EXPECT_EQ(a.cable_stiffness, b.cable_stiffness);
  EXPECT_EQ(a.inertia, b.inertia);
  pert.seed = 12;
  const PlantParams c = perturbed_plant(p, pert);
  EXPECT_NE(a.cable_stiffness, c.cable_stiffness);
  for (const PlantParams* x : {&a, &c}) {
    EXPECT_LE(std::abs(x->cable_stiffness / p.cable_stiffness - 1.0), pert.relative);
    EXPECT_LE(std::abs(x->spindle_radius / p.spindle_radius - 1.0), pert.relative);
    EXPECT_LE(((x->damping.array() / p.damping.array()) - 1.0).abs().maxCoeff(), pert.relative);
    EXPECT_LE(((x->inertia.array() / p.inertia.array()) - 1.0).abs().maxCoeff(), pert.relative);
    int changed = 0;
    for (int m = 0; m < kCables; ++m) {
      const double d = std::abs(x->cables[m].rest_length - p.cables[m].rest_length);
      EXPECT_LE(d, pert.rest_length_m);
      changed += d > 0.0;
    }
    EXPECT_EQ(changed, pert.rest_length_cables);
    EXPECT_NO_THROW(PlantModel{*x});
  }
  pert.relative = 0.0;
  pert.rest_length_m = 0.0;
  EXPECT_EQ(perturbed_plant(p, pert).cable_stiffness, p.cable_stiffness);
  pert.relative = 0.8;
  EXPECT_THROW(perturbed_plant(p, pert), std::invalid_argument);
  pert.relative = 0.03;
  pert.rest_length_cables = 7;
  EXPECT_THROW(perturbed_plant(p, pert), std::invalid_argument);
}
