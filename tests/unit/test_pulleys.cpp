// The recti's pulleys (plant/pulley.hpp, 016): their kinematics against a hand computation, the pulley-free plant
// recovered by a head-fixed pulley at each head point, torque as minus the gradient of the elastic energy, the
// linearization, and the configuration (off by default and out of the hash).
#include <gtest/gtest.h>

#include "eyeplant/common/rotation.hpp"
#include "eyeplant/io/view_scene.hpp"
#include "eyeplant/linearize/linearization.hpp"
#include "eyeplant/plant/cable_path.hpp"
#include "eyeplant/plant/plant_config.hpp"
#include "eyeplant/plant/pulley.hpp"
#include "eyeplant/pretension/pretension.hpp"

using namespace eyeplant;

namespace {
Mat3 rotation_of(const Vec3& r) { return quat_from_rvec(r).toRotationMatrix(); }

PlantParams with_pulleys(double fraction, bool wrap = false) {
  PlantParams p = default_plant_params();
  p.cable_wrapping = wrap;
  p.pulleys.enabled = true;
  p.pulleys.fraction = fraction;
  p.pulleys.position = default_pulley_positions(p);
  return p;
}

const std::vector<Vec3>& orientations() {
  static const std::vector<Vec3> r = {Vec3::Zero(), rvec_from_az_el_deg(25.0, 0.0), rvec_from_az_el_deg(-30.0, 10.0),
                                      rvec_from_az_el_deg(10.0, -20.0), Vec3(0.05, -0.08, 0.1)};
  return r;
}
}  // namespace

TEST(Pulleys, KinematicsAtFractionsZeroAndHalfAgainstAHandComputation) {
  const Vec3 w0(-0.034, -0.045, 0.002);
  const Mat3 r = Eigen::AngleAxisd(0.4, Vec3(0, 0.6, 0.8)).toRotationMatrix();  // 22.9 deg about (0, 0.6, 0.8)
  EXPECT_LT((pulley_point(r, w0, 0.0) - w0).norm(), 1e-15);
  // by hand: half the angle about the same axis, by Rodrigues' formula
  const Vec3 n(0, 0.6, 0.8);
  const double a = 0.2;
  const Vec3 by_hand = w0 * std::cos(a) + n.cross(w0) * std::sin(a) + n * n.dot(w0) * (1 - std::cos(a));
  EXPECT_LT((pulley_point(r, w0, 0.5) - by_hand).norm(), 1e-15);
  EXPECT_LT((pulley_point(r, w0, 1.0) - r * w0).norm(), 1e-15);  // the whole rotation: the pulley moves with the globe
  // half-way twice is the whole way
  const Mat3 half = Eigen::AngleAxisd(0.2, n).toRotationMatrix();
  EXPECT_LT((pulley_point(half, pulley_point(half, w0, 1.0), 1.0) - r * w0).norm(), 1e-15);
}

TEST(Pulleys, AHeadFixedPulleyAtEachHeadPointIsThePulleyFreePlant) {
  for (bool wrap : {false, true}) {
    PlantParams plain = default_plant_params(), p = plain;
    plain.cable_wrapping = p.cable_wrapping = wrap;
    p.pulleys.enabled = true;
    p.pulleys.fraction = 0.0;
    for (int m = 0; m < kRecti; ++m) p.pulleys.position[m] = p.cables[m].head_insertion;
    const PlantModel a(plain), b(p);
    PlantData da, db;
    for (const Vec3& r : orientations())
      for (const Vec6& u : {Vec6::Constant(2.0).eval(), (Vec6() << 0.5, 3.0, 1.0, 0.2, 2.5, 2.0).finished()}) {
        a.eval_cables(rotation_of(r), u, da);
        b.eval_cables(rotation_of(r), u, db);
        EXPECT_EQ(da.tension, db.tension);
        EXPECT_EQ(da.slack_mask, db.slack_mask);
        EXPECT_EQ(da.elastic_torque, db.elastic_torque) << r.transpose();
      }
  }
}

// The eye feels the pull towards each pulley: the torque is minus the gradient of the elastic energy with the pulleys
// held where the orientation puts them (at fraction 0, where they stay anyway, the whole gradient).
TEST(Pulleys, TorqueIsMinusTheGradientOfTheElasticEnergyAtFixedPulleys) {
  for (double f : {0.0, 0.5})
    for (bool wrap : {false, true}) {
      const PlantParams params = with_pulleys(f, wrap);
      const PlantModel model(params);
      PlantData d;
      const Vec6 u = Vec6::Constant(2.0);
      for (const Vec3& r : orientations()) {
        const Mat3 r0 = rotation_of(r);
        // the same plant with each pulley fixed in the head where r0 puts it
        PlantParams held = params;
        held.pulleys.fraction = 0.0;
        for (int m = 0; m < kRecti; ++m) held.pulleys.position[m] = pulley_point(r0, params.pulleys.position[m], f);
        const PlantModel fixed(held);
        auto energy = [&](const Mat3& rr) {
          fixed.eval_cables(rr, u, d);
          double e = 0.0;
          for (int m = 0; m < kCables; ++m)
            e += 0.5 * d.tension(m) * d.tension(m) * params.cables[m].rest_length / params.cable_stiffness;
          return e;
        };
        model.eval_cables(r0, u, d);
        const Vec3 torque = d.elastic_torque;  // head frame: against head-frame rotations exp(theta) R
        Vec3 grad;
        for (int i = 0; i < 3; ++i) {
          const Mat3 plus = Eigen::AngleAxisd(1e-6, Vec3::Unit(i)).toRotationMatrix();
          grad(i) = (energy(plus * r0) - energy(plus.transpose() * r0)) / 2e-6;
        }
        EXPECT_LT((torque + grad).norm(), 1e-6 * std::max(1.0, torque.norm()))
            << "fraction " << f << " wrap " << wrap << " at " << r.transpose();
      }
    }
}

TEST(Pulleys, LinearizationAndPretensionFollowThePulleys) {
  const PlantModel model(with_pulleys(0.5, true));
  const PretensionSolver solver(model);
  for (const Vec3& r : {Vec3::Zero().eval(), rvec_from_az_el_deg(-20.0, 8.0)}) {
    Equilibrium eq;
    eq.eye_in_head = quat_from_rvec(r);
    eq.u = solver.solve(r).u;
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(6);
    EXPECT_LT(local_dynamics(model, eq, zero, zero).norm(), 1e-9);  // the pulley plant's pretension is a rest
    const LinearPlant a = linearize(model, eq);
    Eigen::MatrixXd fa(6, 6);
    for (int j = 0; j < 6; ++j) {
      Eigen::VectorXd e = zero;
      e(j) = 1e-6;
      fa.col(j) = (local_dynamics(model, eq, e, zero) - local_dynamics(model, eq, -e, zero)) / 2e-6;
    }
    EXPECT_LT((a.A - fa).norm() / fa.norm(), 1e-5) << r.transpose();
  }
}

TEST(Pulleys, OffByDefaultOutOfTheHashAndCheckedInTheConfiguration) {
  const PlantParams seeds = default_plant_params();
  EXPECT_FALSE(seeds.pulleys.enabled);
  EXPECT_FALSE(plant_params_to_json(seeds).contains("pulleys"));
  const PlantParams on = plant_params_from_json(nlohmann::json::parse(R"({"pulleys": {"fraction": 0.25}})"));
  EXPECT_TRUE(on.pulleys.enabled);
  EXPECT_EQ(on.pulleys.fraction, 0.25);
  EXPECT_NE(plant_hash(on), plant_hash(seeds));
  for (int m = 0; m < kRecti; ++m) {
    const Vec3& w = on.pulleys.position[m];
    EXPECT_LE(w.x(), -0.85 * seeds.eye_radius + 1e-9) << m;   // behind the centre
    EXPECT_GE(w.norm(), 1.1 * seeds.eye_radius - 1e-9) << m;  // outside the globe
    // on the primary-position path: a wrapped cable's length at primary position is the same with the pulley
    const CablePath path = cable_path(seeds.cables[m].eye_insertion, seeds.cables[m].head_insertion, true);
    const Vec3 to_w = (w - path.leaves).normalized();
    EXPECT_LT((to_w - path.direction).norm(), 1e-9) << m;
  }
  // what it writes reads back as the same plant
  const PlantParams back = plant_params_from_json(plant_params_to_json(on));
  EXPECT_EQ(plant_hash(back), plant_hash(on));
  const PlantParams off = plant_params_from_json(nlohmann::json::parse(R"({"pulleys": {"enabled": false}})"));
  EXPECT_EQ(plant_hash(off), plant_hash(seeds));
  for (const char* bad :
       {R"({"pulleys": {"fraction": 1.5}})", R"({"pulleys": {"positions_mm": {"LR": [0, -10, 0]}}})",
        R"({"pulleys": {"positions_mm": {"IO": [0, -50, 0]}}})", R"({"pulleys": {"fractoin": 0.5}})"}) {
    try {
      plant_params_from_json(nlohmann::json::parse(bad));
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("pulleys"), std::string::npos) << e.what();
    }
  }
}

// The 3D view draws each rectus through its pulley: the drawn path is as long as the plant's cable.
TEST(Pulleys, TheViewDrawsTheCablesThroughThePulleys) {
  const PlantModel model(with_pulleys(0.5));
  const Vec6 u = Vec6::Constant(2.0);
  PlantData d;
  for (const Vec3& r : orientations()) {
    Sample s;
    s.r = r;
    const nlohmann::json f = view_frame(model, s, false, &u);
    model.eval_cables(rotation_of(r), u, d);
    for (int m = 0; m < kCables; ++m) {
      const auto& path = f["cables"][m]["path"];
      ASSERT_EQ(path.size(), m < kRecti ? 3u : 2u);  // insertion, pulley, head point
      double length = 0.0;
      for (std::size_t i = 0; i + 1 < path.size(); ++i)
        length +=
            (Vec3(path[i + 1][0], path[i + 1][1], path[i + 1][2]) - Vec3(path[i][0], path[i][1], path[i][2])).norm();
      EXPECT_NEAR(length, d.length(m) - model.params().spindle_radius * u(m), 1e-12) << m;
      EXPECT_DOUBLE_EQ(f["cables"][m]["tension"].get<double>(), d.tension(m));
    }
  }
}
