// `eyeplant fit` (core/experiments/fit*): the spec's refusals before any work, the recovery of known parameters from
// saccades they produced, a held-out column the fit never reads, and a killed fit resumed from its evaluations.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "eyeplant/analysis/saccade_measures.hpp"
#include "eyeplant/experiments/fit.hpp"
#include "eyeplant/io/fit_json.hpp"
#include "eyeplant/planners/planner_set.hpp"

using namespace eyeplant;
using nlohmann::json;

namespace {
std::filesystem::path fit_temp(const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(::testing::TempDir()) / ("eyeplant_fit_" + name);
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

// 64 saccades of 3 to 26 deg in four directions. Beta moves only the duration each plan chooses, a whole number of
// milliseconds, so the objective is flat between the values of beta at which some row's duration steps, and beta is
// known as finely as those steps lie apart: with 24 rows the flat optimum spans 0.0081-0.0085 (5 %), with 64 less.
constexpr int kRows = 64;

// The data of saccades the linear planner makes with `params` (a sweep cell's), measured as the fit measures them;
// `held_out_scale` multiplies the time-to-peak column, which the fits below hold out.
std::string write_linear_data(const std::filesystem::path& dir, const json& params, double held_out_scale = 1.0) {
  const SweepCell cell = sweep_cell("linear", json::object(), params);
  PlannerSet set(cell.plant);
  const std::string path = (dir / "data.csv").string();
  std::ofstream f(path);
  f << "# saccades of the linear planner at " << params.dump() << "\n";
  f << "amplitude_deg,direction_deg,duration_ms,peak_velocity_deg_s,time_to_peak_ms\n";
  f.precision(10);
  for (int i = 0; i < kRows; ++i) {
    const double a = 3.0 + 23.0 * i / (kRows - 1), dir_deg = 90.0 * (i % 4);
    PlanRequest q = cell.base;
    q.goal = rvec_from_az_el_deg(a * std::cos(dir_deg / kDegPerRad), a * std::sin(dir_deg / kDegPerRad));
    q.execution.noise_seed = static_cast<std::uint64_t>(i + 1);
    const Saccade s = plan_and_execute(set.planner("linear"), set.model(), q);
    EXPECT_TRUE(s.ok()) << a;
    const SaccadeMeasures m = measure_saccade(s.execution.trajectory.samples);
    f << a << "," << dir_deg << "," << m.duration_ms << "," << m.peak_velocity_deg_s << ","
      << m.time_to_peak_ms * held_out_scale << "\n";
  }
  return path;
}

std::string fit_refusal(const json& spec) {
  try {
    parse_fit_spec(spec);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

FitService local_service(PlannerSet& set) {
  return [&set](const SweepCell& c, const std::vector<PlanRequest>& r, const SaccadeService::Done& d) {
    LocalSaccades(set.planner(c.planner), set.model()).run(r, d);
  };
}
}  // namespace

TEST(Fit, SpecsThatCannotBeFittedAreRefusedWithASentence) {
  const std::filesystem::path dir = fit_temp("refusals");
  const std::string data = (dir / "d.csv").string();
  std::ofstream(data) << "# a comment\namplitude_deg,direction_deg,duration_ms\n10,0,40\n20,0,\n";
  const json ok = {
      {"data", data}, {"fit", {"duration_ms"}}, {"planner", "linear"}, {"free", {{"beta", {0.002, 0.02}}}}};
  EXPECT_EQ(fit_refusal(ok), "");
  const FitSpec s = parse_fit_spec(ok);
  ASSERT_EQ(s.rows.size(), 2u);
  EXPECT_TRUE(std::isnan(s.rows[1].measured[0]));  // an empty cell: not measured
  auto with = [&](const char* key, const json& v) {
    json j = ok;
    j[key] = v;
    return fit_refusal(j);
  };
  EXPECT_NE(with("free", {{"weights.nonsense", {0, 1}}}).find("unknown cost term"), std::string::npos);
  EXPECT_NE(with("free", {{"speed", {0, 1}}}).find("cannot be fitted"), std::string::npos);
  EXPECT_NE(with("free", {{"plant.no_such_field", {0, 1}}}).find("no_such_field"), std::string::npos);
  EXPECT_NE(with("free", {{"beta", {0.001, 2.0}}}).find("beta at its high bound 2"), std::string::npos);
  EXPECT_NE(with("free", {{"plant.cable_stiffness_N", {0.01, 20}}}).find("cable_stiffness_N at its low bound"),
            std::string::npos);
  EXPECT_NE(with("free", {{"window", {1.5, 8}}}).find("whole"), std::string::npos);
  EXPECT_NE(with("free", {{"beta", {0.02, 0.002}}}).find("low < high"), std::string::npos);
  EXPECT_NE(with("fit", {"peak_velocity_deg_s"}).find("has no column peak_velocity_deg_s"), std::string::npos);
  EXPECT_NE(with("fit", {"speed"}).find("not a column"), std::string::npos);
  EXPECT_NE(with("fixed", {{"beta", 0.01}}).find("both free and fixed"), std::string::npos);
  EXPECT_NE(with("start", {{"beta", 0.5}}).find("within its bounds"), std::string::npos);
  EXPECT_NE(with("data", "/no/such.csv").find("cannot read"), std::string::npos);
  const std::string far = (dir / "far.csv").string();
  std::ofstream(far) << "amplitude_deg,direction_deg,duration_ms\n10,0,40\n50,0,130\n";
  const std::string r = with("data", far);
  EXPECT_NE(r.find("data row 2"), std::string::npos) << r;
  EXPECT_NE(r.find("outside the goal range"), std::string::npos) << r;
  // a recording's saccades.csv: text columns beside the measures, its failed rows left out
  const std::string rec = (dir / "saccades.csv").string();
  std::ofstream(rec)
      << "index,name,status,start_az_deg,start_el_deg,amplitude_deg,direction_deg,duration_ms,source\n"
         "0,g0,ok,1,-2,10,45,52,robot:a\n1,g1,out_of_range,0,0,12,0,60,robot:a\n2,g2,ok,0,0,8,180,47,x\n";
  json from_recording = ok;
  from_recording["data"] = rec;
  const FitSpec r2 = parse_fit_spec(from_recording);
  ASSERT_EQ(r2.rows.size(), 2u);
  EXPECT_EQ(r2.rows[0].start_az_deg, 1.0);
  EXPECT_EQ(r2.rows[0].start_el_deg, -2.0);
  EXPECT_EQ(r2.rows[1].direction_deg, 180.0);
  EXPECT_EQ(r2.rows[1].measured[0], 47.0);
  const std::string bad = (dir / "bad.csv").string();
  std::ofstream(bad) << "amplitude_deg,direction_deg,duration_ms\n10,0,forty\n";
  EXPECT_NE(with("data", bad).find("line 2, duration_ms: 'forty' is not a number"), std::string::npos);
}

TEST(Fit, TheCommandRefusesBeforeAnyWork) {
  const std::filesystem::path dir = fit_temp("cli_refusal");
  std::ofstream(dir / "d.csv") << "amplitude_deg,direction_deg,duration_ms\n10,0,40\n";
  std::ofstream(dir / "spec.json") << R"({"data": "d.csv", "fit": ["duration_ms"], "planner": "linear",
                                          "free": {"weights.energy": [0, 2e6]}})";
  const std::string cmd = std::string(EYEPLANT_BIN) + " fit " + (dir / "spec.json").string() + " --out " +
                          (dir / "out").string() + " --local 2>&1";
  std::FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int st = pclose(p);
  EXPECT_NE(WEXITSTATUS(st), 0) << out;
  EXPECT_NE(out.find("weights.energy at its high bound"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "out")) << out;
}

// The issue's recovery test: saccades planned with known beta and energy weight on the linear planner, fitted from
// another start, give both back within 2 %; time to peak is held out, predicted and never read: the same fit over a
// data file whose time-to-peak column is tripled makes the same calls with the same objectives.
TEST(Fit, RecoversBetaAndTheEnergyWeightAndNeverReadsTheHeldOutColumn) {
  const std::filesystem::path dir = fit_temp("recovery");
  const json truth = {{"beta", 0.0085}, {"weights.energy", 0.4}};
  const std::string data = write_linear_data(dir, truth);
  const json j = {{"data", data},
                  {"fit", {"duration_ms", "peak_velocity_deg_s"}},
                  {"planner", "linear"},
                  {"free", {{"beta", {0.003, 0.02}}, {"weights.energy", {0.1, 1.5}}}},
                  {"start", {{"beta", 0.005}, {"weights.energy", 0.9}}},
                  {"intervals", false}};
  const FitSpec spec = parse_fit_spec(j);
  PlannerSet set(default_plant_params());
  FitEvaluations e(dir / "evaluations.jsonl", spec, local_service(set), [](const std::string&) {});
  const FitResult r = run_fit(spec, e);
  EXPECT_NEAR(r.optimum[0], 0.0085, 0.02 * 0.0085) << "beta";
  EXPECT_NEAR(r.optimum[1], 0.4, 0.02 * 0.4) << "energy";
  EXPECT_LT(r.objective_optimum, 1e-4);
  EXPECT_GT(r.objective_start, 10 * r.objective_optimum);
  // the held-out column is predicted: the model's time to peak is the data's (it made them)
  for (std::size_t i = 0; i < spec.rows.size(); ++i)
    EXPECT_NEAR(r.predictions[i].predicted[2], spec.rows[i].measured[2], 2.0) << i;

  const std::filesystem::path other = fit_temp("recovery_held_out");
  json j2 = j;
  j2["data"] = write_linear_data(other, truth, 3.0);
  const FitSpec spec2 = parse_fit_spec(j2);
  ASSERT_NE(spec2.rows[3].measured[2], spec.rows[3].measured[2]);
  FitEvaluations e2(dir / "evaluations.jsonl", spec2, local_service(set), [](const std::string&) {});
  const FitResult r2 = run_fit(spec2, e2);
  EXPECT_EQ(r2.computed, 0u);  // every evaluation reused: the predictions do not depend on the measures
  ASSERT_EQ(e2.history().size(), e.history().size());
  for (std::size_t k = 0; k < e.history().size(); ++k) {
    EXPECT_EQ(e2.history()[k].first, e.history()[k].first) << k;
    EXPECT_EQ(e2.history()[k].second, e.history()[k].second) << k;
  }
}

// A one-parameter fit with its profile interval: the interval holds the optimum, and the profile's edges lie where
// the objective crosses the threshold (checked by evaluating just inside and just outside them).
TEST(Fit, TheProfileIntervalHoldsTheOptimumAndEndsAtTheThreshold) {
  const std::filesystem::path dir = fit_temp("profile");
  const std::string data = dir / "d.csv";
  // Carpenter's human durations: the linear planner cannot meet them exactly, so the optimum has residuals
  std::ofstream(data) << "amplitude_deg,direction_deg,duration_ms\n5,0,32\n10,0,43\n15,0,54\n20,0,65\n25,0,76\n";
  const FitSpec spec = parse_fit_spec(
      {{"data", data}, {"fit", {"duration_ms"}}, {"planner", "linear"}, {"free", {{"beta", {0.002, 0.05}}}}});
  PlannerSet set(default_plant_params());
  FitEvaluations e(dir / "evaluations.jsonl", spec, local_service(set), [](const std::string&) {});
  const FitResult r = run_fit(spec, e);
  ASSERT_EQ(r.intervals.size(), 1u) << r.intervals_note;
  const FitInterval& i = r.intervals[0];
  EXPECT_LE(i.low, r.optimum[0]);
  EXPECT_GE(i.high, r.optimum[0]);
  EXPECT_GT(r.objective_optimum, 0.0);
  EXPECT_NEAR(r.threshold / r.objective_optimum, 1.0 + std::pow(2.7764451, 2) / 4, 1e-5);  // t(0.975; 4)^2 / 4
  const double step = 1e-3 * (0.05 - 0.002);
  if (!i.at_low_bound) {
    EXPECT_GT(e.objective(std::vector<double>{i.low - 2 * step}), r.threshold);
  }
  if (!i.at_high_bound) {
    EXPECT_GT(e.objective(std::vector<double>{i.high + 2 * step}), r.threshold);
  }
  EXPECT_LE(e.objective(std::vector<double>{0.5 * (i.low + r.optimum[0])}), r.threshold);
  EXPECT_LE(e.objective(std::vector<double>{0.5 * (i.high + r.optimum[0])}), r.threshold);
}

// fit.json and table.csv (io/fit_json) state the typed result: each column's RMS relative error over the rows that
// measure it (computed here by hand), failures counted apart, a whole-numbered parameter as a whole number, the
// intervals with the bounds they reach, and the provenance as given with the spec and the data's hash.
TEST(Fit, TheResultFilesStateTheTypedResult) {
  const std::filesystem::path dir = fit_temp("result_files");
  FitProblem p;
  p.data_hash = "0123abcd";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  p.rows = {{5, 0, 0, 0, {40, nan, 20}}, {10, 90, 1, 2, {50, 300, nan}}, {20, 0, 0, 0, {60, 400, 30}}};
  p.fitted = {0};
  p.free = {{"beta", 0.002, 0.05, 0.01, false}, {"window", 2, 10, 5, true}};
  FitResult r;
  r.start = {0.01, 5};
  r.optimum = {0.0123, 7.0};
  r.objective_start = 2.0, r.objective_optimum = 0.5;
  r.predictions = {{"ok", 5.1, {44, 250, 22}}, {"ok", 9.9, {45, 330, 25}}, {"no plan", nan, {nan, nan, nan}}};
  r.residuals = 3;
  r.threshold = 0.9;
  r.intervals = {{0.01, 0.05, false, true}, {6, 8, false, false}};
  r.calls = 11, r.calls_for_intervals = 4, r.computed = 9, r.reused = 6;
  Provenance made_by = provenance(default_plant_params(), "linear", "", 1, PlanRequest{});
  made_by.servers = std::vector<std::string>{"s1"};
  write_fit_results(dir, p, r, json{{"data", "d.csv"}}, made_by);

  std::ifstream in(dir / "fit.json");
  const json j = json::parse(in);
  EXPECT_DOUBLE_EQ(j["fitted"]["beta"].get<double>(), 0.0123);
  EXPECT_TRUE(j["fitted"]["window"].is_number_integer()) << j["fitted"].dump();
  EXPECT_EQ(j["fitted"]["window"].get<int>(), 7);
  EXPECT_EQ(j["bounds"]["window"], json({2.0, 10.0}));
  const json& d = j["columns"]["duration_ms"];
  EXPECT_EQ(d["role"], "fitted");
  EXPECT_EQ(d["rows"].get<int>(), 3);
  EXPECT_EQ(d["failed"].get<int>(), 1);
  EXPECT_NEAR(d["rms_relative_error"].get<double>(), std::sqrt((0.1 * 0.1 + 0.1 * 0.1) / 2), 1e-12);
  const json& v = j["columns"]["peak_velocity_deg_s"];
  EXPECT_EQ(v["role"], "predicted");
  EXPECT_EQ(v["rows"].get<int>(), 2);
  EXPECT_EQ(v["failed"].get<int>(), 1);
  EXPECT_NEAR(v["rms_relative_error"].get<double>(), 30.0 / 300, 1e-12);  // row 2 alone: row 1 unmeasured, row 3 failed
  const json& t = j["columns"]["time_to_peak_ms"];                        // measured by rows 1 and 3; row 3 failed
  EXPECT_EQ(t["rows"].get<int>(), 2);
  EXPECT_NEAR(t["rms_relative_error"].get<double>(), 2.0 / 20, 1e-12);
  EXPECT_EQ(j["failed_saccades_at_optimum"].get<int>(), 1);
  EXPECT_EQ(j["evaluations"]["calls"].get<int>(), 15);
  EXPECT_EQ(j["intervals"]["ci95"]["beta"], json({0.01, 0.05}));
  EXPECT_EQ(j["intervals"]["reaches_bound"], json({{"beta", {false, true}}})) << j["intervals"].dump();
  EXPECT_EQ(j["provenance"]["planner"], "linear");
  EXPECT_EQ(j["provenance"]["servers"], json({"s1"}));
  EXPECT_EQ(j["provenance"]["spec"]["data"], "d.csv");
  EXPECT_EQ(j["provenance"]["data_hash"], "0123abcd");

  std::ifstream table(dir / "table.csv");
  std::vector<std::string> lines;
  for (std::string l; std::getline(table, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[2], "1,10,90,1,2,ok,9.9,50,45,300,330,,25,,0.55555556");
  EXPECT_EQ(lines[3].substr(0, 19), "2,20,0,0,0,no plan,");
}

// evaluations.jsonl's lines (io/fit_json): a line reads back as the rows it was written from (a measure it lacks as
// NaN, a status as given); a line cut short (a killed fit's, a full disk's), one of another row count, one whose
// rows lack a field and one whose key is no text are not read; the key is the same for the same values and differs for
// others.
TEST(Fit, AnEvaluationLineReadsBackAndACutOrForeignOneIsNot) {
  const std::filesystem::path dir = fit_temp("evaluation_line");
  const std::string data = dir / "d.csv";
  std::ofstream(data) << "amplitude_deg,direction_deg,duration_ms\n5,0,32\n10,90,43\n";
  const FitSpec spec = parse_fit_spec(
      {{"data", data}, {"fit", {"duration_ms"}}, {"planner", "linear"}, {"free", {{"beta", {0.002, 0.05}}}}});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<FitPrediction> rows(2);
  rows[0].amplitude_deg = 5.02;
  rows[0].predicted = {41.0, 310.5, 19.25};
  rows[1].status = "not one movement: the speed fell below 10 % of its peak after 3 of 10 deg";
  rows[1].amplitude_deg = 9.5;
  rows[1].predicted = {nan, nan, nan};
  const std::vector<double> x = {0.01}, other = {0.02};
  const std::string key = evaluation_key(spec, x);
  EXPECT_EQ(key, evaluation_key(spec, std::vector<double>{0.01}));
  EXPECT_NE(key, evaluation_key(spec, other));
  const std::string line = evaluation_line(key, spec, x, {"local"}, rows);
  ASSERT_EQ(line.back(), '\n');
  const std::optional<HeldEvaluation> e = parse_evaluation_line(line.substr(0, line.size() - 1), rows.size());
  ASSERT_TRUE(e);
  EXPECT_EQ(e->key, key);
  ASSERT_EQ(e->rows.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(e->rows[i].status, rows[i].status) << i;
    EXPECT_EQ(e->rows[i].amplitude_deg, rows[i].amplitude_deg) << i;
    for (int c = 0; c < kFitColumnCount; ++c)
      EXPECT_TRUE(e->rows[i].predicted[c] == rows[i].predicted[c] ||
                  (std::isnan(e->rows[i].predicted[c]) && std::isnan(rows[i].predicted[c])))
          << i << " " << kFitColumns[c];
  }
  EXPECT_FALSE(parse_evaluation_line(line.substr(0, line.size() / 2), rows.size()));
  EXPECT_FALSE(parse_evaluation_line(line, rows.size() + 1));
  json foreign = json::parse(line);
  foreign["rows"][1].erase("status");
  EXPECT_FALSE(parse_evaluation_line(foreign.dump(), rows.size()));
  json numbered = json::parse(line);
  numbered["key"] = 5;
  EXPECT_FALSE(parse_evaluation_line(numbered.dump(), rows.size()));
}

// A line a kill or a full disk cut short stays unread, and the evaluation appended after it starts a line of its own:
// a third run reads it back instead of evaluating it again.
TEST(Fit, AnEvaluationAfterALineCutShortIsReadBack) {
  const std::filesystem::path dir = fit_temp("cut_line");
  const std::string data = dir / "d.csv";
  std::ofstream(data) << "amplitude_deg,direction_deg,duration_ms\n5,0,32\n10,0,43\n20,0,65\n";
  const FitSpec spec = parse_fit_spec(
      {{"data", data}, {"fit", {"duration_ms"}}, {"planner", "linear"}, {"free", {{"beta", {0.002, 0.05}}}}});
  PlannerSet set(default_plant_params());
  const std::filesystem::path file = dir / "evaluations.jsonl";
  auto quiet = [](const std::string&) {};
  {
    FitEvaluations e(file, spec, local_service(set), quiet);
    e.objective(std::vector<double>{0.01});
    e.objective(std::vector<double>{0.02});
  }
  std::filesystem::resize_file(file, std::filesystem::file_size(file) - 40);  // the second line cut short
  {
    FitEvaluations e(file, spec, local_service(set), quiet);
    e.objective(std::vector<double>{0.03});
    e.objective(std::vector<double>{0.02});
    EXPECT_EQ(e.computed(), 2u);  // the cut line is evaluated again
  }
  FitEvaluations e(file, spec, local_service(set), quiet);
  for (double beta : {0.01, 0.02, 0.03}) e.objective(std::vector<double>{beta});
  EXPECT_EQ(e.computed(), 0u);
  EXPECT_EQ(e.reused(), 3u);
}
