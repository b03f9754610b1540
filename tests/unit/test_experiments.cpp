// Paradigms (001 section 2.2) and the experiment runner: counts, ranges, chaining, resuming.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "analysis/population.hpp"
#include "experiments/experiment.hpp"
#include "experiments/preferred_torsion.hpp"
#include "experiments/stimulation.hpp"
#include "planners/goal_torsion.hpp"
#include "planners/linear/linear_planner.hpp"

using namespace eyeplant;

TEST(Paradigms, HaveTheSeedsSizesAndRanges) {
  EXPECT_EQ(make_paradigm("targets-24").goals.size(), 24u);
  const Paradigm z = make_paradigm("zero-initial", 3), c = make_paradigm("continuous", 3),
                 h = make_paradigm("horizontal-continuous", 3);
  EXPECT_EQ(z.goals.size(), 199u);
  EXPECT_EQ(c.goals.size(), 298u);
  EXPECT_EQ(h.goals.size(), 202u);
  EXPECT_FALSE(z.continuous);
  EXPECT_TRUE(c.continuous && h.continuous);
  for (const Target& t : c.goals) {
    EXPECT_LE(std::abs(t.goal.y()), 0.3);
    EXPECT_LE(std::abs(t.goal.z()), 0.3);
    EXPECT_EQ(t.goal.x(), 0.0);
  }
  for (const Target& t : h.goals) {
    EXPECT_EQ(t.goal.y(), 0.0);
    const double steps = (t.goal.z() + 0.3) / 0.012;
    EXPECT_NEAR(steps, std::round(steps), 1e-9);  // on the 0.012 rad/2 grid
  }
  EXPECT_EQ(make_paradigm("zero-initial", 3).goals[7].goal, z.goals[7].goal);  // seeded
  EXPECT_NE(make_paradigm("zero-initial", 4).goals[7].goal, z.goals[7].goal);
  EXPECT_THROW(make_paradigm("saccadic-dance"), std::invalid_argument);
}

TEST(Experiment, ContinuousRunChainsAndResumesWithoutRedoing) {
  const PlantModel model(default_plant_params());
  const LinearPlanner planner(model);
  LocalSaccades service(planner, model);
  Paradigm p = make_paradigm("continuous", 2);
  p.goals.resize(6);
  const std::string dir = ::testing::TempDir() + "/eyeplant_experiment";
  std::filesystem::remove_all(dir);
  const auto first = run_paradigm(service, p, dir);
  ASSERT_EQ(first.size(), 6u);
  for (std::size_t i = 1; i < first.size(); ++i) EXPECT_EQ(first[i].start, first[i - 1].samples.back().r);  // chained
  // interrupt: keep the header, three rows and half of the fourth
  std::ifstream in(dir + "/saccades.csv");
  std::string text, line;
  for (int k = 0; k < 4 && std::getline(in, line); ++k) text += line + "\n";
  std::getline(in, line);
  in.close();
  std::ofstream(dir + "/saccades.csv") << text << line.substr(0, line.size() / 2);
  int planned = 0;
  const auto resumed = run_paradigm(
      service, p, dir,
      [&](std::size_t, const std::string&, const Saccade* r, const std::string&) { planned += r != nullptr; });
  EXPECT_EQ(planned, 3);  // only the unfinished ones
  ASSERT_EQ(resumed.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i)
    EXPECT_LT((resumed[i].samples.back().r - first[i].samples.back().r).norm(), 1e-8) << i;
  const auto loaded = load_records(dir);
  EXPECT_EQ(loaded.size(), 6u);
  const nlohmann::json s = write_results(dir, loaded, "continuous");
  EXPECT_EQ(s["saccades"], 6);
  EXPECT_TRUE(std::filesystem::exists(dir + "/summary.json"));
  EXPECT_TRUE(s.contains("cross_coupling"));
  for (const char* f : {"endpoints", "main_sequence", "listing_plane", "cross_coupling", "commands"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/figures/" + f + ".gp")) << f;
}

TEST(Stimulation, LateralAndMedialPulsesLeaveListingsPlaneLinearlyInElevation) {
  // 001 Fig. 15: the straight-cable plant does not implement the half-angle rule; the torsion a horizontal
  // pulse elicits grows linearly with the initial elevation, with opposite signs for LR and MR.
  const PlantModel model(default_plant_params());
  const PretensionSolver pre(model);
  const std::string dir = ::testing::TempDir() + "/eyeplant_stimulation";
  const nlohmann::json j = stimulation_lr_mr(pre, local_physics(model), dir);
  EXPECT_TRUE(std::filesystem::exists(dir + "/figures/stimulation_lr_mr.gp"));
  if (std::system("command -v gnuplot > /dev/null") == 0) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/figures/stimulation_lr_mr.png"));
  }
  const nlohmann::json rows = compare_stimulation_with_seeds(j, "stimulation-lr-mr");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_NEAR(rows[0]["ours"].get<double>(), j["LR"]["delta_rx_vs_ry"]["slope"].get<double>(), 1e-15);
  EXPECT_GT(j["LR"]["delta_rx_vs_ry"]["slope"].get<double>(), 0.0);
  EXPECT_LT(j["MR"]["delta_rx_vs_ry"]["slope"].get<double>(), 0.0);
  EXPECT_GT(j["LR"]["delta_rx_vs_ry"]["r2"].get<double>(), 0.99);
  EXPECT_GT(j["MR"]["delta_rx_vs_ry"]["r2"].get<double>(), 0.99);
  EXPECT_GT(j["LR"]["horizontal_movement_deg_at_primary"].get<double>(), 5.0);   // LR turns the eye right
  EXPECT_LT(j["MR"]["horizontal_movement_deg_at_primary"].get<double>(), -5.0);  // MR turns it left
  const nlohmann::json so =
      stimulation_so(pre, local_physics(model), ::testing::TempDir() + "/eyeplant_stimulation_so");
  EXPECT_GT(so["SO"]["delta_rx_vs_rz"]["r2"].get<double>(), 0.99);
}

TEST(PreferredTorsion, EachGazeHoldsCheapestAtItsPreferredTorsion) {
  // The search against independent pretension solves either side of each optimum, and the plane through
  // the optima. The seeds' plane tilts leftward in the xy projection (a < 0, 001 Fig. 6); the plant's
  // asymmetry is the cause they name, so its preferred torsion must tilt the same way.
  const PlantModel model(default_plant_params());
  const PretensionSolver pre(model);
  const std::string dir = ::testing::TempDir() + "/eyeplant_preferred_torsion";
  PreferredTorsionOptions o;
  o.step_deg = 20.0;  // a 3 x 3 grid
  const nlohmann::json j = preferred_torsion(pre, dir, o);
  ASSERT_EQ(j["grid"].size(), 9u);
  EXPECT_TRUE(std::filesystem::exists(dir + "/figures/preferred_torsion.gp"));
  const auto effort = [&](const Vec3& r) { return pre.solve(r).u.squaredNorm(); };
  std::vector<Vec3> optima;
  for (const auto& g : j["grid"]) {
    const Vec3 r(g["preferred_r_x"].get<double>(), g["r_y"].get<double>(), g["r_z"].get<double>());
    const double at = effort(r);
    EXPECT_NEAR(at, g["effort_at_preferred"].get<double>(), 1e-6 * at);
    EXPECT_LE(at, effort(r + Vec3(2e-3, 0, 0)) + 1e-9) << r.transpose();
    EXPECT_LE(at, effort(r - Vec3(2e-3, 0, 0)) + 1e-9) << r.transpose();
    EXPECT_LE(at, g["effort_at_zero_torsion"].get<double>() + 1e-9);
    optima.push_back(r);
    // at a fixed line of sight: no turn about it 0.2 deg either side holds cheaper
    const Vec3 gaze(0.0, g["r_y"].get<double>(), g["r_z"].get<double>());
    const double tau = g["line_of_sight_torsion_deg"].get<double>() / kDegPerRad, h = 0.2 / kDegPerRad;
    const double f = effort(turned_about_gaze(gaze, tau));
    EXPECT_LE(f, effort(turned_about_gaze(gaze, tau + h)) + 1e-9) << gaze.transpose();
    EXPECT_LE(f, effort(turned_about_gaze(gaze, tau - h)) + 1e-9) << gaze.transpose();
  }
  EXPECT_LT(j["line_of_sight_plane"]["alpha"].get<double>(), 0.0);
  const ListingFit plane = fit_listing_plane(optima);
  EXPECT_NEAR(j["plane"]["alpha"].get<double>(), plane.alpha, 1e-12);
  EXPECT_LT(plane.alpha, 0.0);
  EXPECT_LT(plane.width_deg, 1.0);
  const nlohmann::json rows = compare_preferred_torsion_with_seeds(j);
  EXPECT_NEAR(rows[1]["ours"].get<double>(), std::atan(plane.alpha) * 180.0 / kPi, 1e-9);
}
