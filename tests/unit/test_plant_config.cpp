// The plant configuration file: defaults round-trip, partial files override, bad ones are refused by field.
#include <gtest/gtest.h>

#include "plant/plant_config.hpp"
#include "plant/plant_model.hpp"

using namespace eyeplant;
using nlohmann::json;

namespace {
std::string refusal(const json& j) {
  try {
    plant_params_from_json(j);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(PlantConfig, DefaultsRoundTrip) {
  const PlantParams p = default_plant_params();
  const json j = plant_params_to_json(p);
  const PlantParams q = plant_params_from_json(j);
  EXPECT_EQ(plant_params_to_json(q), j);
  EXPECT_EQ(plant_hash(p), plant_hash(q));
  // the file holds the head-frame table (z up): IR's eye insertion is at the bottom of the globe
  EXPECT_DOUBLE_EQ(j["cables"]["IR"]["eye_insertion_mm"][2].get<double>(), -40.0);
  EXPECT_DOUBLE_EQ(j["spindle_radius_m"].get<double>(), 0.010);
}

TEST(PlantConfig, PartialFileOverridesOnlyWhatItNames) {
  const PlantParams p = plant_params_from_json(json{{"spindle_radius_m", 0.009}, {"head", {{"enabled", true}}}});
  EXPECT_DOUBLE_EQ(p.spindle_radius, 0.009);
  EXPECT_TRUE(p.head.enabled);
  EXPECT_DOUBLE_EQ(p.cable_stiffness, 20.0);
  EXPECT_NE(plant_hash(p), plant_hash(default_plant_params()));
}

TEST(PlantConfig, HashIgnoresRangesButNotPhysics) {
  PlantParams a = default_plant_params(), b = a, c = a;
  b.ranges.goal_range = 0.2;
  c.damping(1) = 0.05;
  EXPECT_EQ(plant_hash(a), plant_hash(b));
  EXPECT_NE(plant_hash(a), plant_hash(c));
}

TEST(PlantConfig, MeaninglessValuesAreRefusedByField) {
  EXPECT_NE(refusal({{"spindle_radius_m", -0.01}}).find("'spindle_radius_m'"), std::string::npos);
  EXPECT_NE(refusal({{"eye", {{"inertia_kg_m2", {1e-4, 1e-4, 5e-4}}}}}).find("'eye.inertia_kg_m2'"), std::string::npos);
  EXPECT_NE(refusal({{"cables", {{"SO", {{"rest_length_mm", 0}}}}}}).find("'cables.SO.rest_length_mm'"), std::string::npos);
  EXPECT_NE(refusal({{"cables", {{"MR", {{"eye_insertion_mm", {7.7, 20.0, 0.0}}}}}}}).find("must lie on the globe"), std::string::npos);
  EXPECT_NE(refusal({{"ranges", {{"motor_max_rad", -1}}}}).find("'ranges.motor_max_rad'"), std::string::npos);
  EXPECT_NE(refusal({{"integrator", {{"rk4_substeps", 0}}}}).find("'integrator.rk4_substeps'"), std::string::npos);
  EXPECT_NE(refusal({{"head", {{"enabled", true}, {"neck_damping_N_m_s", {1, -1, 1}}}}}).find("'head.neck_damping_N_m_s[1]'"), std::string::npos);
}

TEST(PlantConfig, MalformedFieldsAreRefusedByField) {
  EXPECT_NE(refusal({{"spindle_radius", 0.01}}).find("'spindle_radius' is not a known field"), std::string::npos);
  EXPECT_NE(refusal({{"cables", {{"XX", json::object()}}}}).find("'cables.XX' is not a known field"), std::string::npos);
  EXPECT_NE(refusal({{"eye", {{"damping_N_m_s", {0.04, 0.04}}}}}).find("three numbers"), std::string::npos);
  EXPECT_NE(refusal({{"cable_stiffness_N", "twenty"}}).find("'cable_stiffness_N' must be a number"), std::string::npos);
  EXPECT_NE(refusal({{"integrator", {{"method", "euler"}}}}).find("'integrator.method'"), std::string::npos);
  EXPECT_NE(refusal({{"format", "other/2"}}).find("'format'"), std::string::npos);
  EXPECT_NE(refusal(json::array()).find("must be a JSON object"), std::string::npos);
}

TEST(PlantConfig, ModelRefusesInvalidParamsToo) {
  PlantParams p = default_plant_params();
  p.cable_stiffness = std::nan("");
  EXPECT_THROW(PlantModel{p}, std::invalid_argument);
}

TEST(PlantConfig, CableWrappingIsAnOptionThatLeavesStraightPlantsTheirHash) {
  const PlantParams straight = default_plant_params();
  EXPECT_FALSE(plant_params_to_json(straight).contains("cable_wrapping"));
  const PlantParams wrapped = plant_params_from_json(json{{"cable_wrapping", true}});
  EXPECT_TRUE(wrapped.cable_wrapping);
  EXPECT_TRUE(plant_params_from_json(plant_params_to_json(wrapped)).cable_wrapping);  // round trip
  EXPECT_NE(plant_hash(wrapped), plant_hash(straight));
  EXPECT_THROW(plant_params_from_json(json{{"cable_wrapping", 1}}), std::invalid_argument);
}
