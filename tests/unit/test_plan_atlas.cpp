// The plan atlas (issue 33): an atlas' node gives back the plan solved there, a plan started from the atlas ends where
// the cold path's does (as near as 15 evaluations per candidate tell: duration, cost, final error), a 2D goal's too
// (and its torsion), what has no atlas plans cold, and a file that is not the atlas written is refused with a sentence.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "eyeplant/common/rotation.hpp"
#include "eyeplant/execution/saccade.hpp"
#include "eyeplant/planners/atlas/atlas_file.hpp"
#include "eyeplant/planners/physics/physics_planner.hpp"
#include "eyeplant/planners/planner_set.hpp"
#include "eyeplant/plant/plant_config.hpp"

using namespace eyeplant;

namespace {
// Goals from primary position only, 5 x 5 over the goal range (25 physics plans, about a second).
const AtlasGrid kSmall{1, 5};

struct Fixture {
  PlantModel model{default_plant_params()};
  PretensionSolver pretension{model};
  EquilibriumMap map = EquilibriumMap::cached(pretension);
  PhysicsPlanner planner{model, {}, &map};
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

const PlanAtlas& small_atlas() {
  static const PlanAtlas a = PlanAtlas::build(fixture().planner, kSmall);
  return a;
}

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "eyeplant-test-atlas";
  std::filesystem::create_directories(dir);
  return dir / name;
}

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

std::string load_error(const std::filesystem::path& p, const std::string& key) {
  try {
    load_atlas(p, key);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return {};
}

// Plans with and without the atlas (the same planner, its hook set and cleared).
std::pair<Saccade, Saccade> warm_and_cold(const PlanRequest& req) {
  Fixture& f = fixture();
  f.planner.use_warm_starts(&small_atlas());
  Saccade warm = plan_and_execute(f.planner, f.model, req);
  f.planner.use_warm_starts(nullptr);
  Saccade cold = plan_and_execute(f.planner, f.model, req);
  return {std::move(warm), std::move(cold)};
}

// A plan from the atlas ends where the cold one does (the goal at az, el deg, for the message): J(D) is flat near its
// minimum (docs/model.md "Duration search"), so the durations agree to 10 ms; 15 L-BFGS evaluations per candidate do
// not quite converge, so the atlas' plan may end lower than the cold one, never 2 % higher.
void expect_same_optimum(const Saccade& warm, const Saccade& cold, double az, double el) {
  ASSERT_TRUE(warm.ok()) << warm.message;
  ASSERT_TRUE(cold.ok()) << cold.message;
  EXPECT_TRUE(warm.plan.warm_started);
  SCOPED_TRACE(std::to_string(az) + ", " + std::to_string(el) + " deg: D " + std::to_string(warm.plan.duration_ms) +
               " / " + std::to_string(cold.plan.duration_ms) + " ms, J " + std::to_string(warm.plan.costs.total) +
               " / " + std::to_string(cold.plan.costs.total));
  EXPECT_NEAR(warm.plan.duration_ms, cold.plan.duration_ms, 10);
  EXPECT_LT(warm.plan.costs.total, 1.02 * cold.plan.costs.total);
  EXPECT_LT(warm.execution.metrics.final_error_deg, 0.05);
  EXPECT_NEAR(warm.execution.metrics.final_error_deg, cold.execution.metrics.final_error_deg, 0.02);
}
}  // namespace

TEST(PlanAtlas, EveryNodeIsSolvedAndGivesBackItsOwnPlan) {
  const PlanAtlas& a = small_atlas();
  ASSERT_EQ(a.nodes().size(), 25u);
  EXPECT_EQ(a.solved(), 25);
  for (std::size_t i = 0; i < a.nodes().size(); ++i) {
    // at a node the interpolation is that node alone: its duration and weights, and the plan planned cold there
    const std::optional<WarmStart> w = a.warm_start(a.start_of(i), a.goal_of(i));
    ASSERT_TRUE(w);
    EXPECT_EQ(w->duration_ms, a.nodes()[i].duration_ms);
    EXPECT_LT((w->weights - a.nodes()[i].weights).norm(), 1e-12);
  }
  PlanRequest req;
  req.goal = a.goal_of(7);
  const Plan p = fixture().planner.plan(req);
  EXPECT_EQ(p.duration_ms, a.nodes()[7].duration_ms);
  EXPECT_NEAR(p.costs.total, a.nodes()[7].cost, 1e-9 * p.costs.total);
  // the main sequence runs through it: the largest saccades (the corners) last longer than the smallest (primary)
  EXPECT_GT(a.nodes()[0].duration_ms, a.nodes()[12].duration_ms + 30);
}

TEST(PlanAtlas, PlansFromTheAtlasEndWhereTheColdPathDoes) {
  // goals between the nodes (the atlas' spacing is 0.15 rad/2, about 17 deg)
  for (const auto& [az, el] : std::vector<std::pair<double, double>>{{10, 5}, {-7, 12}, {18, -14}, {-22, -3}, {3, 1}}) {
    PlanRequest req;
    req.goal = rvec_from_az_el_deg(az, el);
    const auto [warm, cold] = warm_and_cold(req);
    EXPECT_FALSE(cold.plan.warm_started);
    expect_same_optimum(warm, cold, az, el);
  }
}

// A 2D goal: each torsion its search tries is planned from the atlas at that end orientation, and the search ends at
// the torsion, duration and cost of its cold search (J(tau) is flat near its minimum; the torsions came 0.08 deg apart
// at most over seven goals here).
TEST(PlanAtlas, A2DGoalsSearchFromTheAtlasEndsWhereItsColdSearchDoes) {
  for (const auto& [az, el] : std::vector<std::pair<double, double>>{{10, 5}, {-18, -12}}) {
    PlanRequest req;
    req.goal = rvec_from_az_el_deg(az, el);
    req.goal_kind = GoalKind::Gaze;
    const auto [warm, cold] = warm_and_cold(req);
    ASSERT_TRUE(warm.ok()) << warm.message;
    ASSERT_TRUE(cold.ok()) << cold.message;
    EXPECT_TRUE(warm.plan.warm_started);
    EXPECT_FALSE(cold.plan.warm_started);
    const double tau_warm = 2.0 * std::atan(warm.plan.goal.x()) * kDegPerRad,
                 tau_cold = 2.0 * std::atan(cold.plan.goal.x()) * kDegPerRad;
    SCOPED_TRACE(std::to_string(az) + ", " + std::to_string(el) + " deg: torsion " + std::to_string(tau_warm) + " / " +
                 std::to_string(tau_cold) + " deg, D " + std::to_string(warm.plan.duration_ms) + " / " +
                 std::to_string(cold.plan.duration_ms) + " ms, J " + std::to_string(warm.plan.costs.total) + " / " +
                 std::to_string(cold.plan.costs.total));
    EXPECT_NEAR(tau_warm, tau_cold, 0.25);
    EXPECT_NEAR(warm.plan.duration_ms, cold.plan.duration_ms, 10);
    EXPECT_LT(warm.plan.costs.total, 1.02 * cold.plan.costs.total);
    EXPECT_LT(warm.execution.metrics.final_error_deg, 0.05);  // the line of sight's error
    EXPECT_NEAR(warm.execution.metrics.final_error_deg, cold.execution.metrics.final_error_deg, 0.02);
  }
}

// The Gauss-Newton inner solver (ShootingOptions::algorithm, the physics's own) from the atlas ends where the cold
// L-BFGS path does: the same optimum by another method from another start.
TEST(PlanAtlas, GaussNewtonFromTheAtlasEndsWhereColdLbfgsDoes) {
  Fixture& f = fixture();
  ShootingOptions options, lbfgs;
  options.algorithm = BasisAlgorithm::GaussNewton;
  lbfgs.algorithm = BasisAlgorithm::Lbfgs;
  PhysicsPlanner gauss_newton(f.model, options, &f.map), cold_lbfgs(f.model, lbfgs, &f.map);
  ASSERT_EQ(f.planner.algorithm(), BasisAlgorithm::GaussNewton);  // the physics's default (planner_kind.hpp)
  gauss_newton.use_warm_starts(&small_atlas());
  for (const auto& [az, el] : std::vector<std::pair<double, double>>{{10, 5}, {-7, 12}, {18, -14}, {-22, -3}, {3, 1}}) {
    PlanRequest req;
    req.goal = rvec_from_az_el_deg(az, el);
    expect_same_optimum(plan_and_execute(gauss_newton, f.model, req), plan_and_execute(cold_lbfgs, f.model, req), az,
                        el);
  }
}

TEST(PlanAtlas, WhatTheAtlasDoesNotCoverPlansCold) {
  Fixture& f = fixture();
  f.planner.use_warm_starts(&small_atlas());
  PlanRequest req;
  req.goal = rvec_from_az_el_deg(10, 5);
  EXPECT_TRUE(f.planner.plan(req).warm_started);
  PlanRequest weighted = req;  // other weights than the atlas was solved at
  weighted.weights.set("energy", 0.2);
  EXPECT_FALSE(f.planner.plan(weighted).warm_started);
  PlanRequest durations = req;  // durations asked for: exactly those
  durations.durations_ms = {90, 110};
  EXPECT_FALSE(f.planner.plan(durations).warm_started);
  f.planner.use_warm_starts(nullptr);
  // another plant: its planner has another key, so the cache holds no atlas for it and it plans cold
  PlantParams other = default_plant_params();
  other.cable_stiffness *= 1.1;
  const PlantModel model(other);
  const PhysicsPlanner p(model);
  EXPECT_NE(atlas_key(p, kSmall), small_atlas().key());
  EXPECT_FALSE(cached_atlas(p, kSmall));
  EXPECT_FALSE(p.plan(req).warm_started);
}

TEST(PlanAtlas, AFileThatIsNotTheAtlasWrittenIsRefusedWithASentence) {
  const PlanAtlas& a = small_atlas();
  const auto path = scratch("atlas.json");
  save_atlas(path, a);
  const PlanAtlas back = load_atlas(path, a.key());
  EXPECT_EQ(back.solved(), a.solved());
  const Vec3 goal = rvec_from_az_el_deg(10, 5);
  EXPECT_LT((back.warm_start(Vec3::Zero(), goal)->weights - a.warm_start(Vec3::Zero(), goal)->weights).norm(), 1e-12);
  const std::string text = read(path);
  EXPECT_NE(load_error(path, "0123456789abcdef").find("was built for another plant, planner or grid"),
            std::string::npos);
  const auto altered = scratch("altered.json");
  std::string changed = text;
  const std::size_t at = changed.find("\"duration_ms\":") + 14;
  changed[at] = changed[at] == '9' ? '8' : '9';  // a node's duration, still valid JSON
  write(altered, changed);
  EXPECT_NE(load_error(altered, a.key()).find("checksum does not match"), std::string::npos);
  write(altered, text.substr(0, text.size() / 2));
  EXPECT_NE(load_error(altered, a.key()).find("is corrupt"), std::string::npos);
  EXPECT_NE(load_error(scratch("absent.json"), a.key()).find("cannot read"), std::string::npos);
}

TEST(PlanAtlas, APlannerSetBuildsCachesAndUsesItsAtlas) {
  PlannerSet set(default_plant_params());
  EXPECT_FALSE(set.planner(PlannerKind::Physics).plan({}).warm_started);
  // a corrupt file where the atlas is cached is said and built again, not used
  const auto& physics = dynamic_cast<const ShootingPlanner&>(set.planner(PlannerKind::Physics));
  const auto path = cached_atlas_path(physics, kSmall);
  std::filesystem::create_directories(path.parent_path());
  write(path, "{\"format\": \"eyeplant-atlas/1\"}");
  const PlanAtlas& a = set.prepare_atlas(PlannerKind::Physics, kSmall);
  EXPECT_EQ(a.solved(), 25);
  EXPECT_EQ(set.atlas_progress(PlannerKind::Physics), 1.0);
  PlanRequest req;
  req.goal = rvec_from_az_el_deg(10, 5);
  EXPECT_TRUE(set.planner(PlannerKind::Physics).plan(req).warm_started);
  EXPECT_EQ(load_atlas(path, a.key()).solved(), 25);  // the cache holds it now
  EXPECT_THROW(set.prepare_atlas(PlannerKind::Linear), std::invalid_argument);
}
