// The plant configuration file: defaults round-trip, partial files override, bad ones are refused by field.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "eyeplant/common/file_lock.hpp"
#include "eyeplant/plant/cache.hpp"
#include "eyeplant/plant/plant_config.hpp"
#include "eyeplant/plant/plant_model.hpp"
#include "eyeplant/plant/plant_validation.hpp"

using namespace eyeplant;
using nlohmann::json;

namespace {
std::string config_refusal(const json& j) {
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
  EXPECT_NE(config_refusal({{"spindle_radius_m", -0.01}}).find("'spindle_radius_m'"), std::string::npos);
  EXPECT_NE(config_refusal({{"eye", {{"inertia_kg_m2", {1e-4, 1e-4, 5e-4}}}}}).find("'eye.inertia_kg_m2'"),
            std::string::npos);
  EXPECT_NE(config_refusal({{"cables", {{"SO", {{"rest_length_mm", 0}}}}}}).find("'cables.SO.rest_length_mm'"),
            std::string::npos);
  EXPECT_NE(
      config_refusal({{"cables", {{"MR", {{"eye_insertion_mm", {7.7, 20.0, 0.0}}}}}}}).find("must lie on the globe"),
      std::string::npos);
  EXPECT_NE(config_refusal({{"ranges", {{"motor_max_rad", -1}}}}).find("'ranges.motor_max_rad'"), std::string::npos);
  EXPECT_NE(config_refusal({{"integrator", {{"rk4_substeps", 0}}}}).find("'integrator.rk4_substeps'"),
            std::string::npos);
  EXPECT_NE(config_refusal({{"head", {{"enabled", true}, {"neck_damping_N_m_s", {1, -1, 1}}}}})
                .find("'head.neck_damping_N_m_s[1]'"),
            std::string::npos);
}

TEST(PlantConfig, MalformedFieldsAreRefusedByField) {
  EXPECT_NE(config_refusal({{"spindle_radius", 0.01}}).find("'spindle_radius' is not a known field"),
            std::string::npos);
  EXPECT_NE(config_refusal({{"cables", {{"XX", json::object()}}}}).find("'cables.XX' is not a known field"),
            std::string::npos);
  EXPECT_NE(config_refusal({{"eye", {{"damping_N_m_s", {0.04, 0.04}}}}}).find("three numbers"), std::string::npos);
  EXPECT_NE(config_refusal({{"cable_stiffness_N", "twenty"}}).find("'cable_stiffness_N' must be a number"),
            std::string::npos);
  EXPECT_NE(config_refusal({{"integrator", {{"method", "euler"}}}}).find("'integrator.method'"), std::string::npos);
  EXPECT_NE(config_refusal({{"format", "other/2"}}).find("'format'"), std::string::npos);
  EXPECT_NE(config_refusal(json::array()).find("must be a JSON object"), std::string::npos);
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

// Issue 35: values with no physical meaning that passed the checks (a 1 us sample, motor limits of 1e300, integers
// past 2^32 that wrapped into range) are refused with a sentence naming the field, the value and the range.
TEST(PlantConfig, ValuesOutsideTheirPhysicalRangeAreRefusedNamingFieldValueAndRange) {
  const std::string sample = config_refusal({{"integrator", {{"sample_time_s", 1e-6}}}});
  EXPECT_NE(sample.find("'integrator.sample_time_s' is 1e-06, outside the accepted 0.001 .. 0.01 s"), std::string::npos)
      << sample;
  EXPECT_NE(config_refusal({{"integrator", {{"sample_time_s", 0.0015}}}}).find("not a whole number of milliseconds"),
            std::string::npos);
  EXPECT_EQ(config_refusal({{"integrator", {{"sample_time_s", 0.002}}}}), "");
  const std::string low = config_refusal({{"ranges", {{"motor_min_rad", -1e300}}}});
  EXPECT_NE(low.find("'ranges.motor_min_rad' is -1e+300, outside the accepted -50 .. 50 rad"), std::string::npos)
      << low;
  const std::string high = config_refusal({{"ranges", {{"motor_max_rad", 1e300}}}});
  EXPECT_NE(high.find("'ranges.motor_max_rad' is 1e+300, outside the accepted -50 .. 50 rad"), std::string::npos)
      << high;
  // integers are checked before they are narrowed: 2^32 + 1 used to become 1
  const std::string wrapped = config_refusal({{"integrator", {{"rk4_substeps", 4294967297LL}}}});
  EXPECT_NE(wrapped.find("'integrator.rk4_substeps' is 4.29497e+09, outside the accepted 1 .. 1000"), std::string::npos)
      << wrapped;
  EXPECT_NE(config_refusal({{"integrator", {{"rk4_substeps", -4294967295LL}}}}).find("outside the accepted 1 .. 1000"),
            std::string::npos);
  EXPECT_NE(config_refusal({{"integrator", {{"rk4_substeps", 18446744073709551615ULL}}}})
                .find("outside the accepted 1 .. 1000"),
            std::string::npos);
  const std::string hold = config_refusal({{"motor_noise", {{"hold_ms", 4294967299LL}}}});
  EXPECT_NE(hold.find("'motor_noise.hold_ms' is 4.29497e+09, outside the accepted 1 .. 1000 ms"), std::string::npos)
      << hold;
  EXPECT_EQ(plant_params_from_json({{"integrator", {{"rk4_substeps", 4}}}}).integrator.rk4_substeps, 4);
  // the physics' constants, each with its range
  EXPECT_NE(config_refusal({{"cable_stiffness_N", 1e308}})
                .find("'cable_stiffness_N' is 1e+308, outside the accepted 0.1 .. 1000 N"),
            std::string::npos);
  EXPECT_NE(config_refusal({{"eye", {{"damping_N_m_s", {0.04, 1e9, 0.04}}}}})
                .find("'eye.damping_N_m_s[1]' is 1e+09, outside the accepted 0 .. 10 N m s"),
            std::string::npos);
  EXPECT_NE(
      config_refusal({{"eye", {{"inertia_kg_m2", {50.0, 50.0, 50.0}}}}}).find("'eye.inertia_kg_m2[0]' is 50, outside"),
      std::string::npos);
  EXPECT_NE(config_refusal({{"cables", {{"SO", {{"rest_length_mm", 1e6}}}}}})
                .find("'cables.SO.rest_length_mm' is 1e+06, outside the accepted 1 .. 1000 mm"),
            std::string::npos);
  EXPECT_NE(config_refusal({{"cables", {{"LR", {{"head_insertion_mm", {1e7, 0.0, 0.0}}}}}}})
                .find("'cables.LR.head_insertion_mm[0]' is 1e+07"),
            std::string::npos);
  EXPECT_NE(config_refusal({{"head", {{"enabled", true}, {"neck_stiffness_N_m_per_rad", {1e12, 1, 1}}}}})
                .find("'head.neck_stiffness_N_m_per_rad[0]'"),
            std::string::npos);
  EXPECT_NE(config_refusal({{"ranges", {{"tension_floor_N", 1e200}}}}).find("'ranges.tension_floor_N' is 1e+200"),
            std::string::npos);
  EXPECT_NE(config_refusal({{"integrator", {{"cvode_rtol", 0.5}}}})
                .find("'integrator.cvode_rtol' is 0.5, outside the accepted 1e-14 .. 0.01"),
            std::string::npos);
  // every default lies inside its range
  EXPECT_EQ(config_refusal(plant_params_to_json(default_plant_params())), "");
}

// README "Plant configuration" states every range the checks hold, as the table in plant_validation.cpp has it.
TEST(PlantConfig, TheReadmeStatesEveryRange) {
  std::ifstream in(std::string(EYEPLANT_SOURCE_DIR) + "/README.md");
  std::stringstream readme;
  readme << in.rdbuf();
  auto str = [](double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  };
  for (const PlantFieldRange& r : plant_field_ranges()) {
    const std::string row = "| `" + std::string(r.field) + "` | " + str(r.min) + " .. " + str(r.max) + " |";
    EXPECT_NE(readme.str().find(row), std::string::npos) << "README lacks the row " << row;
  }
}

// Issue 35: the plant cache on disk was never pruned. prune_cache removes the least recently used plants' folders
// until the cache is under its bound, never a folder in use (`keep`) or one whose lock a training holds.
TEST(PlantCache, TheLeastRecentlyUsedFoldersGoFirstAndNoneInUse) {
  const std::filesystem::path root = ::testing::TempDir() + "/eyeplant_prune_cache";
  std::filesystem::remove_all(root);
  const char* before = std::getenv("XDG_CACHE_HOME");
  const std::string saved = before ? before : "";
  setenv("XDG_CACHE_HOME", root.c_str(), 1);
  const auto now = std::filesystem::file_time_type::clock::now();
  const auto folder = [&](const std::string& hash, int minutes_ago) {
    const std::filesystem::path d = cache_root() / hash;
    std::filesystem::create_directories(d);
    std::ofstream(d / "narx.json") << std::string(1000, 'x');
    std::filesystem::last_write_time(d, now - std::chrono::minutes(minutes_ago));
  };
  folder("oldest", 50);
  folder("old-training", 40);
  folder("old-in-use", 30);
  folder("recent", 20);
  folder("newest", 10);
  const FileLock training(cache_root() / "old-training" / "narx.json.lock");
  // 5000 bytes: "oldest" goes (4000), the training's and the one in use are passed over, "recent" goes (3000)
  const std::vector<std::string> removed = prune_cache(3500, {"old-in-use"});
  EXPECT_EQ(removed, (std::vector<std::string>{"oldest", "recent"}));
  for (const char* kept : {"old-training", "old-in-use", "newest"})
    EXPECT_TRUE(std::filesystem::exists(cache_root() / kept));
  EXPECT_TRUE(prune_cache(3500).empty());  // under its bound: nothing more goes
  // a plant named again is the most recently used
  const std::filesystem::path used = plant_cache_dir(default_plant_params());
  EXPECT_GT(std::filesystem::last_write_time(used), now - std::chrono::seconds(5));
  if (before)
    setenv("XDG_CACHE_HOME", saved.c_str(), 1);
  else
    unsetenv("XDG_CACHE_HOME");
}
