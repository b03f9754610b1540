// Paradigms (001 section 2.2) and the experiment runner: counts, ranges, chaining, resuming.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "eyeplant/analysis/population.hpp"
#include "eyeplant/experiments/experiment.hpp"
#include "eyeplant/experiments/experiment_report.hpp"
#include "eyeplant/experiments/experiment_run.hpp"
#include "eyeplant/experiments/preferred_torsion.hpp"
#include "eyeplant/experiments/stimulation.hpp"
#include "eyeplant/io/analysis_json.hpp"
#include "eyeplant/io/experiment_json.hpp"
#include "eyeplant/io/provenance.hpp"
#include "eyeplant/io/run_options.hpp"
#include "eyeplant/io/sweep_spec_json.hpp"
#include "eyeplant/planners/goal_torsion.hpp"
#include "eyeplant/planners/linear/linear_planner.hpp"
#include "eyeplant/plant/plant_config.hpp"
#include "eyeplant/plant/plant_perturbation.hpp"

using namespace eyeplant;

namespace {
// The report step of a result alone (no comparison), as run_experiment's callers write it.
void report(const std::filesystem::path& dir, const std::string& name, ExperimentData data) {
  ExperimentResult r;
  r.experiment = name;
  r.data = std::move(data);
  write_experiment_report(dir, r);
}
}  // namespace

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
  write_experiment_report(dir, paradigm_result("continuous", loaded));
  const nlohmann::json s = nlohmann::json::parse(std::ifstream(dir + "/summary.json"));
  EXPECT_EQ(s["saccades"], 6);
  EXPECT_TRUE(std::filesystem::exists(dir + "/summary.json"));
  EXPECT_TRUE(s.contains("cross_coupling"));
  for (const char* f : {"endpoints", "main_sequence", "listing_plane", "cross_coupling", "commands"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/figures/" + f + ".gp")) << f;
}

namespace {
// A robot that is not the model, on the physics: each plan of the nominal model runs on a plant drawn 3 % about it,
// then up to two corrective saccades, each aimed where the model's end o landed^-1 o goal lands on the goal
// (saccadic adaptation's corrected aim, as `eyeplant execute --corrections` aims them).
struct PerturbedRobot final : SaccadeService {
  const PlantModel& model;
  const Planner& planner;
  const PlantModel robot;
  PerturbedRobot(const PlantModel& m, const Planner& p)
      : model(m), planner(p), robot(perturbed_plant(m.params(), PlantPerturbation{7})) {}
  Saccade one(const PlanRequest& req) const {
    const Plan plan = planner.plan(req);
    Saccade s = join(plan, execute_plan(robot, req, plan));
    Vec3 end = plan.goal, landed = resting_orientation(s.execution.trajectory.samples);
    for (int n = 0; n < 2 && gaze_angle_deg(landed, plan.goal) > 0.05; ++n) {
      PlanRequest r = req;
      r.start = end;
      r.goal = rvec_compose(end, rvec_compose(rvec_inverse(landed), plan.goal));
      r.goal_kind = GoalKind::Orientation;
      const Plan k = planner.plan(r);
      if (!k.ok()) break;
      s.corrections.push_back({r, join(k, execute_plan(robot, r, k))});
      s.corrections.back().request.start = landed;
      landed = resting_orientation(s.corrections.back().saccade.execution.trajectory.samples);
      end = k.goal;
    }
    return s;
  }
  void run(const std::vector<PlanRequest>& requests, const Done& done) override {
    for (std::size_t i = 0; i < requests.size(); ++i) done(i, one(requests[i]), "robot:perturbed");
  }
};

std::vector<std::vector<std::string>> csv_rows(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    rows.emplace_back();
    std::istringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) rows.back().push_back(c);
  }
  return rows;
}
}  // namespace

// Corrective saccades are rows of saccades.csv of their own, after their primary and linked to it; the analyses are
// the primaries' and count the corrective saccades apart; a resumed run and a table of the version before keep them.
TEST(Experiment, CorrectiveSaccadesAreRowsLinkedToTheirPrimaryAndCountedApart) {
  const PlantModel model(default_plant_params());
  const LinearPlanner planner(model);
  PerturbedRobot robot(model, planner);
  Paradigm p = make_paradigm("targets-24");
  p.goals.resize(3);
  const std::string dir = ::testing::TempDir() + "/eyeplant_corrective";
  std::filesystem::remove_all(dir);
  const auto records = run_paradigm(robot, p, dir);
  ASSERT_EQ(records.size(), 3u);

  const auto rows = csv_rows(dir + "/saccades.csv");
  ASSERT_GE(rows.size(), 5u);
  const std::vector<std::string>& header = rows[0];
  ASSERT_EQ(header.size(), 22u);
  EXPECT_EQ(header[18], "source");  // the columns before corrective saccades keep their places
  EXPECT_EQ(header[19], "kind");
  EXPECT_EQ(header[20], "primary");
  std::size_t corrective = 0, n = 0, last_primary = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].size(), 22u);
    if (rows[k][19] == "primary") {
      last_primary = std::stoul(rows[k][0]);
      n = 0;
      EXPECT_EQ(rows[k][20], rows[k][0]);
      continue;
    }
    ++corrective, ++n;
    EXPECT_EQ(rows[k][19], "corrective");
    EXPECT_EQ(std::stoul(rows[k][20]), last_primary) << "right after its primary";
    EXPECT_EQ(std::stoul(rows[k][0]), p.goals.size() + corrective - 1) << "indexed past the goals";
    EXPECT_EQ(rows[k][1], p.goals[last_primary].name + "-c" + std::to_string(n));
    EXPECT_TRUE(std::filesystem::exists(dir + "/trajectories/" + rows[k][0] + ".csv"));
  }
  EXPECT_GT(corrective, 0u);

  // the misses where the eye came to rest, computed here from the in-process runs
  std::vector<double> primary_miss, final_miss;
  std::size_t total = 0;
  for (const SaccadeRecord& r : records) {
    total += r.corrections.size();
    const auto& last = r.corrections.empty() ? r.samples : r.corrections.back().samples;
    Vec3 sum = Vec3::Zero(), sum_primary = Vec3::Zero();
    for (std::size_t k = last.size() - 20; k < last.size(); ++k) sum += last[k].r;
    for (std::size_t k = r.samples.size() - 20; k < r.samples.size(); ++k) sum_primary += r.samples[k].r;
    auto miss = [&](const Vec3& end) {
      return std::hypot(azimuth_deg(end) - azimuth_deg(r.goal), elevation_deg(end) - elevation_deg(r.goal));
    };
    primary_miss.push_back(miss(sum_primary / 20.0));
    final_miss.push_back(miss(sum / 20.0));
  }
  EXPECT_EQ(total + 4, rows.size()) << "a row per primary and per corrective saccade";
  std::sort(primary_miss.begin(), primary_miss.end());
  std::sort(final_miss.begin(), final_miss.end());
  std::printf(
      "%zu corrective saccades after 3 primaries; at rest off the goal: primaries p50 %.3f max %.3f deg, "
      "after the corrections p50 %.3f max %.3f deg\n",
      total, primary_miss[1], primary_miss[2], final_miss[1], final_miss[2]);
  EXPECT_GT(primary_miss[1], 0.1) << "the robot is not the model";
  EXPECT_LT(final_miss[2], primary_miss[1]) << "the corrections bring the eye closer";

  const auto loaded = load_records(dir);
  ASSERT_EQ(loaded.size(), 3u);
  write_experiment_report(dir, paradigm_result("targets-24", loaded));
  const nlohmann::json s = nlohmann::json::parse(std::ifstream(dir + "/summary.json"));
  EXPECT_EQ(s["saccades"], 3);                               // the primaries
  EXPECT_EQ(s["main_sequence"]["vpk_times_d_deg"]["n"], 3);  // the main sequence is theirs
  const nlohmann::json& c = s["corrective_saccades"];
  EXPECT_EQ(c["primary_saccades"], 3);
  EXPECT_EQ(c["corrective_saccades"].get<std::size_t>(), total);
  EXPECT_NEAR(c["per_primary"]["mean"].get<double>(), static_cast<double>(total) / 3.0, 1e-12);
  EXPECT_NEAR(c["primary_error_deg"]["p50"].get<double>(), primary_miss[1], 1e-3);  // the trajectory files' precision
  EXPECT_NEAR(c["final_error_deg"]["p50"].get<double>(), final_miss[1], 1e-3);
  EXPECT_NEAR(c["final_error_deg"]["max"].get<double>(), final_miss[2], 1e-3);
  EXPECT_EQ(c["saccades_with_feedback"], 0);

  // resumed: the last primary and its corrections cut off, only that primary is run again
  std::vector<std::string> kept;
  {
    std::ifstream in(dir + "/saccades.csv");
    for (std::string line; std::getline(in, line);) kept.push_back(line);
  }
  std::size_t cut = kept.size();
  while (cut > 1 && kept[cut - 1].find(",primary,") == std::string::npos) --cut;
  {
    std::ofstream out(dir + "/saccades.csv");
    for (std::size_t k = 0; k + 1 < cut; ++k) out << kept[k] << "\n";
  }
  int planned = 0;
  const auto resumed = run_paradigm(
      robot, p, dir,
      [&](std::size_t, const std::string&, const Saccade* r, const std::string&) { planned += r != nullptr; });
  EXPECT_EQ(planned, 1);
  ASSERT_EQ(resumed.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(resumed[i].corrections.size(), records[i].corrections.size()) << i;
  EXPECT_EQ(csv_rows(dir + "/saccades.csv").size(), rows.size());

  // a table of the version before (no kind, primary, feedback) is read as primaries and rewritten on resumption
  {
    std::ofstream out(dir + "/saccades.csv");
    for (std::size_t k = 0; k < rows.size(); ++k)
      if (k == 0 || rows[k][19] == "primary") {
        std::string line;
        for (std::size_t j = 0; j < 19; ++j) line += (j ? "," : "") + rows[k][j];
        out << line << "\n";
      }
  }
  EXPECT_EQ(load_records(dir).size(), 3u);
  EXPECT_TRUE(load_records(dir)[0].corrections.empty());
  planned = 0;
  run_paradigm(robot, p, dir,
               [&](std::size_t, const std::string&, const Saccade* r, const std::string&) { planned += r != nullptr; });
  EXPECT_EQ(planned, 0);
  const auto upgraded = csv_rows(dir + "/saccades.csv");
  EXPECT_EQ(upgraded[0], header);
  EXPECT_EQ(upgraded.size(), 4u);

  // in a chain, the next saccade starts where the last corrective saccade left the eye
  Paradigm chain = make_paradigm("continuous", 2);
  chain.goals.resize(3);
  std::filesystem::remove_all(dir);
  const auto chained = run_paradigm(robot, chain, dir);
  ASSERT_EQ(chained.size(), 3u);
  EXPECT_FALSE(chained[0].corrections.empty() && chained[1].corrections.empty()) << "a chain through a correction";
  for (std::size_t i = 1; i < chained.size(); ++i) {
    const SaccadeRecord& before =
        chained[i - 1].corrections.empty() ? chained[i - 1] : chained[i - 1].corrections.back();
    EXPECT_EQ(chained[i].start, before.samples.back().r) << i;
  }
}

TEST(Stimulation, LateralAndMedialPulsesLeaveListingsPlaneLinearlyInElevation) {
  // 001 Fig. 15: the straight-cable plant does not implement the half-angle rule; the torsion a horizontal
  // pulse elicits grows linearly with the initial elevation, with opposite signs for LR and MR.
  const PlantModel model(default_plant_params());
  const PretensionSolver pre(model);
  const std::string dir = ::testing::TempDir() + "/eyeplant_stimulation";
  const StimulationLrMrResult result = stimulation_lr_mr(pre, local_physics(model), dir);
  report(dir, "stimulation-lr-mr", result);
  const nlohmann::json j = result_json(result);
  EXPECT_TRUE(std::filesystem::exists(dir + "/figures/stimulation_lr_mr.gp"));
  if (std::system("command -v gnuplot > /dev/null") == 0) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/figures/stimulation_lr_mr.png"));
  }
  const nlohmann::json rows = comparison_json(compare_stimulation_with_seeds(result));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_NEAR(rows[0]["ours"].get<double>(), j["LR"]["delta_rx_vs_ry"]["slope"].get<double>(), 1e-15);
  EXPECT_GT(j["LR"]["delta_rx_vs_ry"]["slope"].get<double>(), 0.0);
  EXPECT_LT(j["MR"]["delta_rx_vs_ry"]["slope"].get<double>(), 0.0);
  EXPECT_GT(j["LR"]["delta_rx_vs_ry"]["r2"].get<double>(), 0.99);
  EXPECT_GT(j["MR"]["delta_rx_vs_ry"]["r2"].get<double>(), 0.99);
  EXPECT_GT(j["LR"]["horizontal_movement_deg_at_primary"].get<double>(), 5.0);   // LR turns the eye right
  EXPECT_LT(j["MR"]["horizontal_movement_deg_at_primary"].get<double>(), -5.0);  // MR turns it left
  const nlohmann::json so =
      result_json(stimulation_so(pre, local_physics(model), ::testing::TempDir() + "/eyeplant_stimulation_so"));
  EXPECT_GT(so["SO"]["delta_rx_vs_rz"]["r2"].get<double>(), 0.99);
}

// The report step writes what the run returned: summary.json's fit and comparison are the result's, the provenance
// is as given, the options choose the figures and the MAT file (a paradigm's only), and nothing is written by the run
// itself but its samples.
TEST(Stimulation, TheReportStepWritesWhatTheRunReturned) {
  const PlantModel model(default_plant_params());
  const PretensionSolver pre(model);
  const std::filesystem::path dir = ::testing::TempDir() + "/eyeplant_stimulation_report";
  std::filesystem::remove_all(dir);
  ExperimentResult r;
  r.experiment = "stimulation-so";
  r.data = stimulation_so(pre, local_physics(model), dir);
  EXPECT_TRUE(std::filesystem::exists(dir / "stimulation.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "summary.json")) << "the run renders nothing";
  const StimulationSoResult& so = std::get<StimulationSoResult>(r.data);
  r.comparison = compare_stimulation_with_seeds(so);
  r.provenance.seed = 7;
  write_experiment_report(dir, r, {true, std::nullopt});
  EXPECT_FALSE(std::filesystem::exists(dir / "figures"));
  EXPECT_FALSE(std::filesystem::exists(dir / "results.mat")) << "a paradigm's only";
  const nlohmann::json s = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
  ASSERT_EQ(s["SO"]["start_rz"].size(), so.start_rz.size());
  for (std::size_t i = 0; i < so.start_rz.size(); ++i) {
    EXPECT_EQ(s["SO"]["start_rz"][i].get<double>(), so.start_rz[i]);
    EXPECT_EQ(s["SO"]["delta_rx"][i].get<double>(), so.delta_rx[i]);
  }
  // the fit in the file is the line through the file's own points
  const LineFit again =
      fit_line(s["SO"]["start_rz"].get<std::vector<double>>(), s["SO"]["delta_rx"].get<std::vector<double>>());
  EXPECT_NEAR(s["SO"]["delta_rx_vs_rz"]["slope"].get<double>(), again.b, 1e-12);
  EXPECT_NEAR(s["SO"]["delta_rx_vs_rz"]["r2"].get<double>(), again.r2, 1e-12);
  ASSERT_EQ(s["comparison"].size(), r.comparison.size());
  EXPECT_EQ(s["comparison"][1]["ours"].get<double>(), so.delta_rx_vs_rz.b);
  EXPECT_NEAR(s["comparison"][1]["gap"].get<double>(), so.delta_rx_vs_rz.b - 0.15, 1e-15);
  EXPECT_FALSE(s["comparison"][1].contains("source"));
  EXPECT_EQ(s["provenance"]["seed"], 7);
  EXPECT_FALSE(s.contains("headlines"));
  write_experiment_report(dir, r);
  EXPECT_TRUE(std::filesystem::exists(dir / "figures" / "stimulation_so.gp"));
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
  const PreferredTorsionResult result = preferred_torsion(pre, dir, o);
  report(dir, "preferred-torsion", result);
  const nlohmann::json j = result_json(result);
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
  const nlohmann::json rows = comparison_json(compare_preferred_torsion_with_seeds(result));
  EXPECT_NEAR(rows[1]["ours"].get<double>(), std::atan(plane.alpha) * 180.0 / kPi, 1e-9);
}

// A provenance (execution/provenance) as io writes it: the plant's hash, the planner's effective weights (its
// defaults with the request's changes), the durations named, and who ran it; run.json's options (io/run_options) are
// the part that decides the saccades, without the version, servers or claim, and their differences are named.
TEST(Provenance, ItsJsonStatesThePlanAndRunJsonKeepsWhatDecidesTheSaccades) {
  const PlantParams plant = default_plant_params();
  PlanRequest base;
  base.durations_ms = {51, 90};
  base.weights.set("energy", 0.5);
  Provenance p = provenance(plant, "linear", "", 3, base);
  p.servers = std::vector<std::string>{"s1", "s2"};
  p.claimed_by = "vm:1";
  p.sweep_params = R"({"beta": 0.01, "plant.head.enabled": true})";
  p.velocity_filter = FilterProvenance{9, 3};
  const nlohmann::json j = provenance_json(p);
  EXPECT_EQ(j["plant_hash"], plant_hash(plant));
  EXPECT_EQ(j["seed"], 3);
  EXPECT_EQ(j["planner"], "linear");
  EXPECT_EQ(j["durations_ms"], nlohmann::json({51, 90}));
  EXPECT_EQ(j["duration_search"], "named");
  EXPECT_EQ(j["weights"]["energy"].get<double>(), 0.5);
  const CostWeights defaults = default_weights(PlannerKind::Linear, false, GoalKind::Orientation);
  EXPECT_EQ(j["weights"]["accuracy"].get<double>(), defaults[CostTerm::Accuracy]);
  EXPECT_EQ(j["weights"]["window"].get<int>(), defaults.window);
  EXPECT_EQ(j["servers"], nlohmann::json({"s1", "s2"}));
  EXPECT_EQ(j["sweep_params"]["plant.head.enabled"], true);
  EXPECT_EQ(j["velocity_filter"]["window_samples"], 9);
  EXPECT_FALSE(j.contains("surrogate_hash") || j.contains("robot") || j.contains("from")) << j.dump();

  const nlohmann::json run = run_options_json("targets-24", p, "", std::nullopt);
  EXPECT_EQ(run["experiment"], "targets-24");
  for (const char* key : {"planner", "plant_hash", "seed", "goal", "hold_ms", "durations_ms", "weights"})
    EXPECT_EQ(run[key], j[key]) << key;
  for (const char* key : {"version", "isa", "servers", "claimed_by", "sweep_params", "plant", "velocity_filter"})
    EXPECT_FALSE(run.contains(key)) << key;
  base.weights.set("energy", 0.7);
  const nlohmann::json now = run_options_json("targets-24", provenance(plant, "linear", "", 3, base), "", {{9, 3}});
  EXPECT_EQ(options_differences(run, now), "weights.energy 0.5 (now 0.7); velocity_filter none (now [9,3])");

  // a run that plans nothing states no planner, weights or search
  const nlohmann::json none = provenance_json(provenance(plant, "", "", 1, PlanRequest{}));
  EXPECT_FALSE(none.contains("planner") || none.contains("weights") || none.contains("duration_search"));
  EXPECT_EQ(none["hold_ms"], PlanRequest{}.execution.hold_ms);
}

// The sweep spec's reader (io/sweep_spec_json) accepts the experiments it is given, and refuses another naming them.
TEST(SweepSpec, TheExperimentNamesItIsGivenDecideWhatItAccepts) {
  const nlohmann::json spec = {{"experiment", "targets-24"}, {"grid", {{"beta", {0.01, 0.02}}}}};
  const SweepSpec s = parse_sweep_spec(spec, experiment_names());
  ASSERT_EQ(s.cells.size(), 2u);
  EXPECT_EQ(s.cells[1].experiment, "targets-24");
  EXPECT_EQ(s.cells[1].base.weights.beta.value_or(0.0), 0.02);
  try {
    parse_sweep_spec(spec, {"zero-initial", "continuous"});
    ADD_FAILURE() << "an experiment not among the names given was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "unknown experiment 'targets-24' (known: zero-initial, continuous)");
  }
}
