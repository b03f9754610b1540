// The insertion table in the head-fixed frame (PHYSICS.md), cable lengths and tensions (002 eqs. S3-S5).
#include <gtest/gtest.h>

#include "eyeplant/plant/plant_model.hpp"

using namespace eyeplant;

namespace {
// Torque of one cable at primary position when it alone pulls with unit tension.
Vec3 unit_torque(const PlantModel& model, int m) {
  const CableParams& c = model.params().cables[m];
  return c.eye_insertion.cross((c.head_insertion - c.eye_insertion).normalized());
}
}  // namespace

TEST(PlantGeometry, TorqueDirectionsAtPrimaryPositionFollowAnatomy) {
  const PlantModel model(default_plant_params());
  const Vec3 ir = unit_torque(model, IR), sr = unit_torque(model, SR), mr = unit_torque(model, MR),
             lr = unit_torque(model, LR), io = unit_torque(model, IO), so = unit_torque(model, SO);
  // IR: +y (down), +x (extorsion); SR: -y (up), -x
  EXPECT_GT(ir.y(), 0.0);
  EXPECT_GT(ir.x(), 0.0);
  EXPECT_LT(sr.y(), 0.0);
  EXPECT_LT(sr.x(), 0.0);
  // MR: +z (left, nasal); LR: -z (right); both mostly horizontal
  EXPECT_GT(mr.z(), 5.0 * std::max(std::abs(mr.x()), std::abs(mr.y())));
  EXPECT_LT(lr.z(), -5.0 * std::max(std::abs(lr.x()), std::abs(lr.y())));
  // IO: -y (up), +x, slight -z; SO: +y (down), -x, slight -z (the obliques abduct)
  EXPECT_LT(io.y(), 0.0);
  EXPECT_GT(io.x(), 0.0);
  EXPECT_LT(io.z(), 0.0);
  EXPECT_LT(std::abs(io.z()), 0.3 * std::abs(io.y()));
  EXPECT_GT(so.y(), 0.0);
  EXPECT_LT(so.x(), 0.0);
  EXPECT_LT(so.z(), 0.0);
  EXPECT_LT(std::abs(so.z()), 0.3 * std::abs(so.y()));
}

TEST(PlantGeometry, RestLengthsEqualStraightDistancesAtPrimaryPosition) {
  const PlantParams p = default_plant_params();
  const std::array<double, kCables> printed_mm = {111.5, 108.6, 108.8, 127.9, 72.3, 72.7};  // IR MR SR LR IO SO
  for (int m = 0; m < kCables; ++m) {
    const double straight = (p.cables[m].head_insertion - p.cables[m].eye_insertion).norm();
    EXPECT_NEAR(1e3 * straight, printed_mm[m], 0.1) << kCableNames[m];
    EXPECT_NEAR(p.cables[m].rest_length, straight, 1e-4) << kCableNames[m];
  }
}

TEST(PlantGeometry, InsertionsLieOnTheGlobe) {
  const PlantParams p = default_plant_params();
  for (int m = 0; m < kCables; ++m)
    EXPECT_NEAR(p.cables[m].eye_insertion.norm(), p.eye_radius, 0.5e-3) << kCableNames[m];
}

TEST(PlantGeometry, TensionAtPrimaryComesFromTheSpindleTerm) {
  // 002 eqs. S4-S5: at primary position l - l0 = (|Q-P| - l0) + r_sp u, and |Q-P| = l0 up to the table's rounding.
  const PlantModel model(default_plant_params());
  PlantData d;
  const Vec6 u = Vec6::Constant(2.0);
  model.eval_cables(Mat3::Identity(), u, d);
  const PlantParams& p = model.params();
  for (int m = 0; m < kCables; ++m) {
    const double expected = p.cable_stiffness / p.cables[m].rest_length * p.spindle_radius * u(m);
    EXPECT_NEAR(d.tension(m), expected, 0.02 * expected) << kCableNames[m];
  }
  EXPECT_EQ(d.slack_mask, 0);
}

TEST(PlantGeometry, TorqueIsTheSumOfInsertionCrossForce) {
  // 002 eq. S3 summed by hand at a rotated eye, against the model's own sum.
  const PlantModel model(default_plant_params());
  const Mat3 r = Eigen::AngleAxisd(0.3, Vec3(0.2, -0.5, 1.0).normalized()).toRotationMatrix();
  Vec6 u;
  u << 2.1, 1.7, 2.4, 2.2, 1.9, 2.0;
  PlantData d;
  model.eval_cables(r, u, d);
  Vec3 sum = Vec3::Zero();
  for (int m = 0; m < kCables; ++m) {
    const CableParams& c = model.params().cables[m];
    const Vec3 q = r * c.eye_insertion;
    const double l = (c.head_insertion - q).norm() + model.params().spindle_radius * u(m);
    const double t = std::max(0.0, model.params().cable_stiffness / c.rest_length * (l - c.rest_length));
    sum += q.cross(t * (c.head_insertion - q).normalized());
  }
  EXPECT_LT((sum - d.elastic_torque).norm(), 1e-14);
}

TEST(PlantGeometry, SlackCableCarriesNoTensionAndIsReported) {
  const PlantModel model(default_plant_params());
  Vec6 u = Vec6::Constant(2.0);
  u(LR) = -1.0;  // the LR cable 10 mm shorter than its rest length: it would push
  PlantData d;
  model.eval_cables(Mat3::Identity(), u, d);
  EXPECT_EQ(d.tension(LR), 0.0);
  EXPECT_EQ(d.slack_mask, 1u << LR);
  // The torque is that of the five taut cables alone.
  Vec3 five = Vec3::Zero();
  for (int m = 0; m < kCables; ++m)
    if (m != LR) five += d.insertion[m].cross(d.tension(m) * d.direction[m]);
  EXPECT_LT((five - d.elastic_torque).norm(), 1e-15);
  // Tension is continuous at the slack boundary: just taut gives a tension near zero.
  const CableParams& c = model.params().cables[LR];
  u(LR) = (c.rest_length - (c.head_insertion - c.eye_insertion).norm()) / model.params().spindle_radius + 1e-6;
  model.eval_cables(Mat3::Identity(), u, d);
  EXPECT_GT(d.tension(LR), 0.0);
  EXPECT_LT(d.tension(LR), 1e-5);
  EXPECT_EQ(d.slack_mask, 0);
}
