// The `eyeplant` tool as a user runs it: a separate process, its exit status and its sentences.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <thread>

#include "eyeplant/identify/plant_fit.hpp"
#include "eyeplant/io/csv.hpp"
#include "eyeplant/plant/plant_config.hpp"
#include "eyeplant/plant/plant_perturbation.hpp"
#include "identify_helpers.hpp"

using namespace eyeplant;

namespace {
struct CliRun {
  int status;
  std::string output;
};

CliRun run(const std::string& args) {
  const std::string cmd = std::string(EYEPLANT_BIN) + " " + args + " 2>&1";
  std::FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

std::string temp(const std::string& name) { return ::testing::TempDir() + "/eyeplant_cli_" + name; }

// A rightward pulse-step from the rest commands, n rows.
std::string write_commands(const std::string& name, int n, double mr_pulse = 0.8) {
  const std::string path = temp(name);
  std::ofstream f(path);
  f << "t_ms,u_IR,u_MR,u_SR,u_LR,u_IO,u_SO\n";
  for (int t = 0; t < n; ++t) {
    const bool pulse = t >= 10 && t < 50;
    f << t << ",2," << (pulse ? mr_pulse : 1.7) << ",2," << (pulse ? 3.0 : 2.3) << ",2,2\n";
  }
  return path;
}
}  // namespace

TEST(Cli, EverySubcommandHasHelp) {
  for (const char* sub :
       {"", "simulate ", "config ", "pretension ", "plan ", "surrogate train ", "surrogate eval ", "step ", "batch ",
        "experiment ", "bridge ", "robot-firmware ", "execute ", "status ", "atlas ", "identify "}) {
    const CliRun r = run(std::string(sub) + "--help");
    EXPECT_EQ(r.status, 0) << sub;
    EXPECT_NE(r.output.find("--help"), std::string::npos) << sub;
  }
  EXPECT_NE(run("simulate --help").output.find("--initial-rvec"), std::string::npos);
}

TEST(Cli, SimulateWritesOneMoreRowThanCommandsAndSaysWhereTheEyeWent) {
  const std::string out = temp("out.csv");
  const CliRun r = run("simulate --commands " + write_commands("ok.csv", 200) + " --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("to azimuth"), std::string::npos);
  const CsvTable t = read_csv(out);
  ASSERT_EQ(t.rows.size(), 201u);
  EXPECT_EQ(t.rows.front()[0], 0.0);
  EXPECT_EQ(t.rows.back()[0], 200.0);
  // the eye went right: r_z < 0 at the end
  EXPECT_LT(t.rows.back()[t.column("r_z")], -0.02);
}

TEST(Cli, SimulateStartsAtTheInitialRotationVector) {
  const std::string out = temp("init.csv");
  const CliRun r =
      run("simulate --commands " + write_commands("init_in.csv", 5) + " --out " + out + " --initial-rvec 0,-0.1,0.05");
  ASSERT_EQ(r.status, 0) << r.output;
  const CsvTable t = read_csv(out);
  EXPECT_EQ(t.rows.front()[t.column("r_y")], -0.1);
  EXPECT_EQ(t.rows.front()[t.column("r_z")], 0.05);
  EXPECT_EQ(t.rows.front()[t.column("w_x")], 0.0);
}

TEST(Cli, BadInputEndsWithASentence) {
  const std::string bad = temp("nan.csv");
  std::ofstream(bad) << "t_ms,u_IR,u_MR,u_SR,u_LR,u_IO,u_SO\n0,2,2,NaN,2,2,2\n";
  CliRun r = run("simulate --commands " + bad + " --out " + temp("x.csv"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("'u_SR': 'NaN' is not a finite number"), std::string::npos) << r.output;

  r = run("simulate --commands " + write_commands("v.csv", 3) + " --out " + temp("x.csv") + " --initial-rvec 0,zero,0");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("three finite numbers"), std::string::npos) << r.output;

  r = run("simulate --commands /nonexistent.csv --out " + temp("x.csv"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("nonexistent.csv"), std::string::npos) << r.output;

  const std::string cfg = temp("bad_config.json");
  std::ofstream(cfg) << R"({"eye": {"damping_N_m_s": [0.04, -1, 0.04]}})";
  r = run("config --print --config " + cfg);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("'eye.damping_N_m_s[1]'"), std::string::npos) << r.output;
}

TEST(Cli, RunawayIsReportedAndTheSamplesSoFarAreKept) {
  const std::string cfg = temp("wide_spindle.json");
  std::ofstream(cfg) << R"({"spindle_radius_m": 0.015})";
  const std::string in = temp("nasal.csv");
  {
    std::ofstream f(in);
    f << "t_ms,u_IR,u_MR,u_SR,u_LR,u_IO,u_SO\n";
    for (int t = 0; t < 3000; ++t) f << t << ",2,3,2,0,2,2\n";
  }
  const std::string out = temp("runaway.csv");
  const CliRun r = run("simulate --commands " + in + " --out " + out + " --config " + cfg);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("runaway"), std::string::npos) << r.output;
  const CsvTable t = read_csv(out);
  EXPECT_GT(t.rows.size(), 10u);
  EXPECT_LT(t.rows.size(), 3001u);
}

TEST(Cli, PrintedConfigReproducesThePlant) {
  const std::string cfg = temp("printed.json");
  const CliRun printed = run("config --print");
  ASSERT_EQ(printed.status, 0);
  std::ofstream(cfg) << printed.output;
  const CliRun hash_default = run("config --hash");
  const CliRun hash_file = run("config --hash --config " + cfg);
  EXPECT_EQ(hash_default.output, hash_file.output);
  EXPECT_EQ(hash_default.output, plant_hash(default_plant_params()) + "\n");
  EXPECT_EQ(load_plant_config(cfg).spindle_radius, default_plant_params().spindle_radius);
}

TEST(Cli, PretensionPrintsTheRestingCommands) {
  CliRun r = run("pretension --json");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_NEAR(j["u_rad"]["IR"].get<double>(), 2.01, 0.02);
  EXPECT_LT(std::abs(j["residual_torque_N_m"][0].get<double>()), 1e-9);
  r = run("pretension --rvec 0.5,0,0");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("cannot be held"), std::string::npos) << r.output;
}

TEST(Cli, PlanReportsThePhysicsAsJsonAndCsv) {
  const std::string out = temp("plan.csv");
  const CliRun r = run("plan --planner linear --goal-deg 15,-5 --durations 90,130,170 --json --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  for (const char* key : {"duration_ms", "final_error_deg", "peak_velocity_deg_s", "slack", "plan_time_ms", "commands"})
    EXPECT_TRUE(j.contains(key)) << key;
  const int d = j["duration_ms"].get<int>();
  EXPECT_GE(j["commands"].size(), static_cast<std::size_t>(d + 100));
  EXPECT_EQ(j["commands"][0].size(), 6u);
  const CsvTable t = read_csv(out);
  EXPECT_EQ(t.rows.size(), j["commands"].size() + 1);
  EXPECT_LT(j["final_error_deg"].get<double>(), 0.5);
  // the end of the CSV is where final_error_deg was measured
  EXPECT_NEAR(t.rows.back()[t.column("r_z")], j["end_rvec"][2].get<double>(), 1e-9);
}

TEST(Cli, PlanRefusesGoalsOutsideTheRange) {
  const CliRun r = run("plan --goal-deg 50,0");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("outside the goal range"), std::string::npos) << r.output;
  EXPECT_NE(run("plan --goal-deg 10").status, 0);
  EXPECT_NE(run("plan --goal-deg 10,0 --planner quantum").status, 0);
}

// 016: a 2D goal (--goal-2d, or --goal 2d) ends on its line of sight at a torsion the costs chose, and says which.
TEST(Cli, A2DGoalReportsTheTorsionItChose) {
  const CliRun r = run("plan --planner linear --goal-2d 0,15 --json");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["goal_kind"], "2d");
  EXPECT_GT(j["weights"]["fixation"].get<double>(), 0.0);
  EXPECT_GE(j["torsion_sweep"].size(), 3u);
  EXPECT_LT(j["final_error_deg"].get<double>(), 0.3);
  const double torsion = j["planned_goal_torsion_deg"].get<double>();
  EXPECT_GT(std::abs(torsion), 0.5);  // 15 deg up is not held cheapest at zero torsion
  // the eye ends at the torsion planned: its 3D error against the zero-torsion goal is that torsion
  EXPECT_NEAR(j["final_rotation_error_deg"].get<double>(), std::abs(torsion), 0.3);
  const CliRun same = run("plan --planner linear --goal-deg 0,15 --goal 2d --json");
  ASSERT_EQ(same.status, 0) << same.output;
  EXPECT_EQ(nlohmann::json::parse(same.output)["planned_goal_torsion_deg"], torsion);
  const CliRun three = run("plan --planner linear --goal-deg 0,15 --json");
  ASSERT_EQ(three.status, 0) << three.output;
  EXPECT_EQ(nlohmann::json::parse(three.output)["weights"]["fixation"], 0.0);  // a 3D goal's hold is fixed
  EXPECT_FALSE(nlohmann::json::parse(three.output).contains("torsion_sweep"));
  // bad input: both goals, neither, a bad kind, a bad 2D goal
  EXPECT_EQ(run("plan --goal-2d 10,0 --goal-deg 10,0").status, 1);
  const CliRun none = run("plan --planner linear");
  EXPECT_EQ(none.status, 1);
  EXPECT_NE(none.output.find("--goal-deg AZ,EL or --goal-2d AZ,EL"), std::string::npos) << none.output;
  EXPECT_EQ(run("plan --goal-deg 10,0 --goal 4d").status, 1);
  const CliRun far = run("plan --goal-2d 60,0");
  EXPECT_EQ(far.status, 1);
  EXPECT_NE(far.output.find("--goal-2d"), std::string::npos) << far.output;
}

// The cost table of docs/model.md is what `eyeplant costs --markdown` prints from the cost table itself, and the
// weights a plan is given are refused by name or echoed back.
TEST(Cli, CostTableIsTheDocsAndWeightsAreCheckedAgainstIt) {
  const CliRun table = run("costs --markdown");
  ASSERT_EQ(table.status, 0) << table.output;
  std::ifstream in(EYEPLANT_SOURCE_DIR "/docs/model.md");
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(doc.find(table.output), std::string::npos)
      << "docs/model.md's cost table differs from `eyeplant costs --markdown`:\n"
      << table.output;
  const CliRun bad = run("plan --planner linear --goal-deg 10,0 --weights energy=1,jerk=2");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.output.find("unknown cost term 'jerk' (the terms are duration, accuracy, energy, equilibrium, "
                            "last_input, expected_accuracy, fixation)"),
            std::string::npos)
      << bad.output;
  const CliRun ok =
      run("plan --planner linear --goal-deg 10,0 --durations 70,90 --weights energy=0.1 --window 3 --json");
  ASSERT_EQ(ok.status, 0) << ok.output;
  const auto j = nlohmann::json::parse(ok.output.substr(ok.output.find('{')));
  EXPECT_EQ(j["weights"]["energy"], 0.1);
  EXPECT_EQ(j["weights"]["accuracy"], 0.33);  // the linear default stays
  EXPECT_EQ(j["weights"]["window"], 3);
  // each planner's window and what a 3D goal weighs, as `costs` states them, are what its plans are given
  const CliRun listed = run("costs --json");
  ASSERT_EQ(listed.status, 0) << listed.output;
  const auto costs = nlohmann::json::parse(listed.output);
  for (const char* planner : {"linear", "physics"}) {
    const CliRun p = run(std::string("plan --planner ") + planner + " --goal-deg 10,0 --json");
    ASSERT_EQ(p.status, 0) << p.output;
    const auto w = nlohmann::json::parse(p.output.substr(p.output.find('{')))["weights"];
    EXPECT_EQ(w["window"], costs["window"][planner]) << planner;
    for (const auto& t : costs["terms"]) {
      if (t["gaze_goals_only"].get<bool>()) {
        EXPECT_EQ(w[t["name"].get<std::string>()], 0.0) << planner << t["name"];
      }
    }
  }
}

// 020: angles that would wrap are refused in degrees, and a step file beyond the wire's bound names the bound
// before any server is sought.
TEST(Cli, AnglesOutsideTheGoalRangeAndOversizeStepsAreRefusedInTheUsersUnits) {
  for (const char* g : {"365,0", "-355,0", "999999725,0", "5,720", "50,0"}) {
    const CliRun r = run(std::string("plan --planner linear --goal-deg ") + g);
    EXPECT_EQ(r.status, 1) << g;
    EXPECT_NE(r.output.find("lies outside the goal range of +-33.4 deg"), std::string::npos) << g << ": " << r.output;
  }
  const CliRun from = run("plan --planner linear --goal-deg 10,0 --from-deg 58,0");
  EXPECT_EQ(from.status, 1);
  EXPECT_NE(from.output.find("--from-deg: the azimuth 58 deg lies outside the goal range"), std::string::npos)
      << from.output;
  const std::string path = temp("steps10001.csv");
  {
    std::ofstream f(path);
    f << "t_ms,u_IR,u_MR,u_SR,u_LR,u_IO,u_SO\n";
    for (int t = 0; t < 10001; ++t) f << t << ",2,2,2,2,2,2\n";
  }
  const CliRun step =
      run("step --commands " + path + " --out " + temp("o.csv") + " --domain 229 --discovery-timeout-s 0.2");
  EXPECT_EQ(step.status, 1);
  EXPECT_NE(step.output.find("at most 10000 commands per step request"), std::string::npos) << step.output;
}

// 017, as a new user met them: each bug of the issue, reproduced and fixed.
TEST(Cli, MisspelledSubcommandsAndOptionsAreNamed) {
  const CliRun typo = run("plna --goal-deg 5,0");
  EXPECT_EQ(typo.status, 1);
  EXPECT_NE(typo.output.find("unknown subcommand 'plna' (did you mean 'plan'?)"), std::string::npos) << typo.output;
  const CliRun bogus = run("--bogus");
  EXPECT_EQ(bogus.status, 1);
  EXPECT_NE(bogus.output.find("unknown option '--bogus'"), std::string::npos) << bogus.output;
  // a mistyped option of a subcommand is named with the nearest it has, as a mistyped subcommand is
  const CliRun option = run("experiment targets-24 --planer linear");
  EXPECT_EQ(option.status, 1);
  EXPECT_NE(option.output.find("unknown option '--planer' (did you mean '--planner'?)"), std::string::npos)
      << option.output;
  const CliRun nested = run("surrogate train --sampels-ms 10");
  EXPECT_NE(nested.output.find(
                "unknown option '--sampels-ms' (did you mean '--samples-ms'?); `eyeplant surrogate train --help`"),
            std::string::npos)
      << nested.output;
  const CliRun experiment = run("experiment foo");
  EXPECT_EQ(experiment.status, 1);
  for (const char* e : {"targets-24", "zero-initial", "continuous", "horizontal-continuous", "stimulation-lr-mr",
                        "stimulation-so", "half-angle", "preferred-torsion", "motor-noise"})
    EXPECT_NE(experiment.output.find(e), std::string::npos) << e << ": " << experiment.output;
}

TEST(Cli, NumberBoundsAreShortSentences) {
  const CliRun theta = run("pretension --theta -1");
  EXPECT_EQ(theta.status, 1);
  EXPECT_NE(theta.output.find("must be 0 or more (got -1)"), std::string::npos) << theta.output;
  EXPECT_LT(theta.output.size(), 300u) << theta.output;  // no 300-digit bound
  const CliRun word = run("pretension --theta abc");
  EXPECT_NE(word.output.find("'abc' is not a finite number"), std::string::npos) << word.output;
  const CliRun beta = run("plan --planner linear --goal-deg 5,0 --beta -2");
  EXPECT_EQ(beta.status, 1);
  EXPECT_NE(beta.output.find("must be 0 or more (got -2)"), std::string::npos) << beta.output;
  EXPECT_NE(run("plan --planner linear --goal-deg 5,0 --beta inf").output.find("'inf' is not a finite number"),
            std::string::npos);
}

// "-0.00" or "-0.0000" as a whole number, not the start of -0.0009
bool has_negative_zero(const std::string& text) { return std::regex_search(text, std::regex(R"(-0\.0+([^0-9]|$))")); }

TEST(Cli, NoNegativeZeroIsPrinted) {
  const CliRun rest = run("pretension");  // at primary position: r = 0, azimuth 0
  ASSERT_EQ(rest.status, 0) << rest.output;
  EXPECT_FALSE(has_negative_zero(rest.output)) << rest.output;
  const std::string out = temp("rest_out.csv");
  const CliRun sim = run("simulate --commands " + write_commands("rest_in.csv", 5, 1.7) + " --out " + out);
  ASSERT_EQ(sim.status, 0) << sim.output;
  EXPECT_FALSE(has_negative_zero(sim.output)) << sim.output;
  EXPECT_TRUE(has_negative_zero("azimuth -0.00 deg") && !has_negative_zero("r = -0.00009"));
  const CliRun plan = run("plan --planner linear --goal-deg 0,8");
  ASSERT_EQ(plan.status, 0) << plan.output;
  EXPECT_FALSE(has_negative_zero(plan.output)) << plan.output;
}

// Excel's UTF-8 byte-order mark and R's write.csv (quoted names, a quoted row-name column) read as plain CSV.
TEST(Cli, SpreadsheetAndRCsvFilesAreRead) {
  const std::string plain = write_commands("plain.csv", 60);
  std::ifstream in(plain);
  std::string header, line;
  std::getline(in, header);
  std::ofstream bom(temp("bom.csv")), r(temp("r.csv"));
  bom << "\xEF\xBB\xBF" << header << "\r\n";
  r << "\"\",\"t_ms\",\"u_IR\",\"u_MR\",\"u_SR\",\"u_LR\",\"u_IO\",\"u_SO\"\n";
  for (int row = 1; std::getline(in, line); ++row) {
    bom << line << "\r\n";
    r << "\"" << row << "\"," << line << "\n";
  }
  bom.close();
  r.close();
  const CliRun a = run("simulate --commands " + plain + " --out " + temp("plain_out.csv"));
  ASSERT_EQ(a.status, 0) << a.output;
  for (const char* f : {"bom.csv", "r.csv"}) {
    const CliRun b = run("simulate --commands " + temp(f) + " --out " + temp(std::string("out_") + f));
    ASSERT_EQ(b.status, 0) << f << ": " << b.output;
    EXPECT_EQ(read_csv(temp(std::string("out_") + f)).rows, read_csv(temp("plain_out.csv")).rows) << f;
  }
}

// A figure's script names its data relative to itself: copied elsewhere, it draws there (PNG and PDF).
TEST(Cli, FigureScriptsRunWhereverTheirFolderGoes) {
  const std::string dir = temp("t24_figures");
  std::filesystem::remove_all(dir);
  const CliRun r = run("experiment targets-24 --planner linear --out " + dir);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("001 eq. 7, zero-initial"), std::string::npos)
      << r.output;  // each reference names its source
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(dir + "/summary.json"));
  for (const auto& row : summary["comparison"]) {
    EXPECT_FALSE(row.value("source", "").empty()) << row.dump();
    EXPECT_NE(row["property"].get<std::string>().find("straight saccades"), 0u) << "0.48 is the continuous paradigm's";
  }
  EXPECT_TRUE(summary["main_sequence"]["duration_ms"].contains("ci95_f"));
  // README's summary.json: how many the paradigm planned, beside those analysed (as a batch's and a sweep cell's)
  EXPECT_EQ(summary["planned"], 24);
  EXPECT_EQ(summary["saccades"], summary["planned"]);
  EXPECT_EQ(summary["provenance"]["duration_search"], "sweep");  // the linear route's own (the nonlinear ones bracket)
  EXPECT_EQ(summary["provenance"]["durations_ms"].size(), 10u);
  // the instruction set the results were computed with, as --version states it (README "The instruction set")
  const std::string isa = summary["provenance"].value("isa", "");
  EXPECT_FALSE(isa.empty());
  EXPECT_NE(run("--version").output.find("(" + isa + ")"), std::string::npos) << isa;
  const std::string moved = temp("moved_figures");
  std::filesystem::remove_all(moved);
  std::filesystem::copy(dir + "/figures", moved);
  std::filesystem::remove(moved + "/main_sequence.png");
  std::filesystem::remove(moved + "/main_sequence.pdf");
  ASSERT_EQ(std::system(
                ("cd / && cd " + moved + " && gnuplot main_sequence.gp && gnuplot -e \"format='pdf'\" main_sequence.gp")
                    .c_str()),
            0);
  EXPECT_GT(std::filesystem::file_size(moved + "/main_sequence.png"), 10000u);
  EXPECT_GT(std::filesystem::file_size(moved + "/main_sequence.pdf"), 5000u);
  EXPECT_TRUE(std::filesystem::exists(dir + "/figures/listing_plane.pdf"));
  // the run drew each figure's PNG and PDF in one gnuplot, one after the other: the PNG is what its script draws alone,
  // and the PDF is a PDF alone
  const auto bytes = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(bytes(dir + "/figures/main_sequence.png"), bytes(moved + "/main_sequence.png"));
  for (const char* f : {"main_sequence", "listing_plane"}) {
    const std::string pdf = bytes(dir + "/figures/" + std::string(f) + ".pdf");
    EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u) << f;
    EXPECT_NE(pdf.find("%%EOF", pdf.size() - 8), std::string::npos) << f;
  }
}

// A relative --out is relative to where the program runs: the figures come as PNG and PDF there too.
TEST(Cli, ARelativeOutputFolderGetsEveryFigureFormat) {
  const std::string cwd = temp("relative_cwd");
  std::filesystem::remove_all(cwd);
  std::filesystem::create_directories(cwd);
  const std::string log = cwd + "/run.log";
  ASSERT_EQ(
      std::system(("cd " + cwd + " && " + EYEPLANT_BIN + " experiment half-angle --out rel > run.log 2>&1").c_str()),
      0);
  std::stringstream said;
  said << std::ifstream(log).rdbuf();
  EXPECT_EQ(said.str().find("warning"), std::string::npos) << said.str();
  EXPECT_TRUE(std::filesystem::exists(cwd + "/rel/figures/half_angle.png"));
  EXPECT_TRUE(std::filesystem::exists(cwd + "/rel/figures/half_angle.pdf"));
}

namespace {
std::size_t complete_rows(const std::string& dir) {
  std::ifstream in(dir + "/saccades.csv");
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += std::count(line.begin(), line.end(), ',') == 21;
  return n > 0 ? n - 1 : 0;  // less the header
}

std::string text_of(const std::string& path) {
  std::stringstream s;
  s << std::ifstream(path).rdbuf();
  return s.str();
}

// `eyeplant ARGS > LOG 2>&1` as a child of its own, to be signalled; in a process group of its own, as a shell runs a
// job, so that kill(-pid, SIGINT) reaches it and its children (gnuplot) as a terminal's Ctrl-C does.
pid_t start(const std::string& args, const std::string& log) {
  const std::string cmd = "exec " + std::string(EYEPLANT_BIN) + " " + args + " > " + log + " 2>&1";
  const char* argv[] = {"sh", "-c", cmd.c_str(), nullptr};
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, "/bin/sh", nullptr, &attr, const_cast<char**>(argv), environ), 0);
  posix_spawnattr_destroy(&attr);
  return pid;
}

int wait_exit(pid_t pid) {
  int st = 0;
  waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -WTERMSIG(st);
}

bool until(const std::function<bool()>& f, std::chrono::seconds limit = std::chrono::seconds(120)) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (!f()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

// A whole PNG: its signature, and the IEND chunk last.
bool whole_png(const std::filesystem::path& p) {
  const std::string b = text_of(p.string());
  return b.size() > 20 && b.compare(1, 3, "PNG") == 0 && b.compare(b.size() - 8, 4, "IEND") == 0;
}
}  // namespace

// The newcomer's case: a folder of one run resumed with other options would mix two runs in one table. It is refused
// with the difference named; the same options resume it ("resuming: N of M"); a finished one says so; --restart
// starts over.
TEST(Cli, AResumedExperimentMustHaveTheSameOptions) {
  const std::string dir = temp("resume_options");
  std::filesystem::remove_all(dir);
  const std::string same = "experiment targets-24 --planner linear --out " + dir;
  const CliRun first = run(same);
  ASSERT_EQ(first.status, 0) << first.output;
  EXPECT_NE(first.output.find("[24/24] "), std::string::npos) << first.output;  // progress as batch prints it
  const CliRun other = run(same + " --seed 2 --weights energy=0.2");
  EXPECT_EQ(other.status, 1) << other.output;
  EXPECT_NE(other.output.find("holds a run made with other options: seed 1 (now 2); weights.energy"), std::string::npos)
      << other.output;
  EXPECT_NE(other.output.find("--restart"), std::string::npos) << other.output;
  EXPECT_EQ(complete_rows(dir), 24u);  // nothing of the first run is lost
  // refused before the narx planner's surrogate is loaded, or trained for a minute where none is cached
  const CliRun narx = run(same.substr(0, same.find(" --planner")) + " --planner narx --out " + dir);
  EXPECT_EQ(narx.status, 1) << narx.output;
  EXPECT_NE(narx.output.find("planner linear (now narx)"), std::string::npos) << narx.output;
  EXPECT_EQ(narx.output.find("surrogate"), std::string::npos) << narx.output;
  const CliRun batch = run("batch --experiment targets-24 --planner physics --out " + dir + " --discovery-timeout-s 1");
  EXPECT_EQ(batch.status, 1) << batch.output;
  EXPECT_NE(batch.output.find("planner linear (now physics)"), std::string::npos)
      << batch.output;  // before any server is sought

  // an interrupted run: the first 10 rows kept
  std::vector<std::string> lines;
  {
    std::ifstream in(dir + "/saccades.csv");
    for (std::string l; std::getline(in, l) && lines.size() < 11;) lines.push_back(l);
  }
  {
    std::ofstream out(dir + "/saccades.csv");
    for (const std::string& l : lines) out << l << "\n";
  }
  const CliRun resumed = run(same);
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("resuming: 10 of 24 already done in " + dir), std::string::npos) << resumed.output;
  EXPECT_NE(resumed.output.find(" left"), std::string::npos) << resumed.output;  // [n/N] with the time left
  EXPECT_EQ(complete_rows(dir), 24u);
  const CliRun finished = run(same);
  ASSERT_EQ(finished.status, 0) << finished.output;
  EXPECT_NE(finished.output.find(dir + " is finished: all 24 saccades were done"), std::string::npos)
      << finished.output;

  const CliRun restarted = run(same + " --seed 2 --restart");
  ASSERT_EQ(restarted.status, 0) << restarted.output;
  EXPECT_EQ(complete_rows(dir), 24u);
  EXPECT_EQ(nlohmann::json::parse(text_of(dir + "/run.json"))["seed"], 2);
  EXPECT_EQ(nlohmann::json::parse(text_of(dir + "/summary.json"))["provenance"]["seed"], 2);
}

// A folder of an older eyeplant (no run.json) holds saccades whose options cannot be checked: refused, not mixed.
TEST(Cli, AFolderWithoutItsOptionsIsNotResumedBlindly) {
  const std::string dir = temp("resume_unrecorded");
  std::filesystem::remove_all(dir);
  ASSERT_EQ(run("experiment targets-24 --planner linear --out " + dir).status, 0);
  std::filesystem::remove(dir + "/run.json");
  const CliRun r = run("experiment targets-24 --planner linear --out " + dir);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("holds 24 saccade(s) of a run whose options were not recorded"), std::string::npos)
      << r.output;
}

// SIGTERM while planning: the run ends at once, says what is kept and how to resume, and the rerun resumes there.
TEST(Cli, AnInterruptSaysWhatIsKeptAndHowToResume) {
  const std::string dir = temp("interrupt_planning"), log = temp("interrupt_planning.log");
  std::filesystem::remove_all(dir);
  const std::string args = "experiment zero-initial --planner linear --threads 1 --out " + dir;
  const pid_t pid = start(args, log);
  ASSERT_TRUE(until([&] { return complete_rows(dir) >= 5; })) << text_of(log);
  kill(pid, SIGTERM);
  EXPECT_EQ(wait_exit(pid), 130) << text_of(log);
  const std::string said = text_of(log);
  const std::size_t kept = complete_rows(dir);
  ASSERT_LT(kept, 199u) << said;
  EXPECT_NE(said.find("interrupted (SIGTERM): " + std::to_string(kept) + " of 199 saccades are kept in " + dir),
            std::string::npos)
      << said;
  EXPECT_NE(said.find("again to resume"), std::string::npos) << said;
  const CliRun again = run(args);
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("resuming: " + std::to_string(kept) + " of 199"), std::string::npos) << again.output;
}

// Ctrl-C (SIGINT) while the figures are drawn: no gnuplot is blamed (the old run ignored SIGINT while gnuplot ran,
// and said "gnuplot could not draw .. (is gnuplot installed?)" for the one the signal killed), and no figure is left
// half drawn.
TEST(Cli, AnInterruptWhileDrawingLeavesNoBrokenFigure) {
  const std::string dir = temp("interrupt_drawing"), log = temp("interrupt_drawing.log");
  std::filesystem::remove_all(dir);
  const pid_t pid = start("experiment targets-24 --planner linear --out " + dir, log);
  const auto drawing = [&] {  // a script written: its gnuplot is starting
    std::error_code ec;
    for (const auto& f : std::filesystem::directory_iterator(dir + "/figures", ec))
      if (f.path().extension() == ".gp") return true;
    return false;
  };
  ASSERT_TRUE(until(drawing)) << text_of(log);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(-pid, SIGINT);  // Ctrl-C: the whole job, gnuplot included
  const int status = wait_exit(pid);
  const std::string said = text_of(log);
  EXPECT_EQ(status, 130) << said;
  EXPECT_EQ(said.find("gnuplot could not draw"), std::string::npos) << said;
  EXPECT_EQ(said.find("is gnuplot installed"), std::string::npos) << said;
  EXPECT_NE(said.find("interrupted (SIGINT): 24 of 24 saccades are kept"), std::string::npos) << said;
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // a gnuplot still running would show its file by now
  for (const auto& f : std::filesystem::directory_iterator(dir + "/figures")) {
    EXPECT_NE(f.path().extension(), ".part") << f.path();
    EXPECT_EQ(f.path().filename().string().find(".tmp."), std::string::npos) << f.path();
    if (f.path().extension() == ".png") {
      EXPECT_TRUE(whole_png(f.path())) << f.path();
    }
  }
}

TEST(Cli, ExperimentListSaysWhatEachIsHowBigAndHowLong) {
  const CliRun r = run("experiment list");
  ASSERT_EQ(r.status, 0) << r.output;
  std::istringstream lines(r.output);
  std::string header;
  std::getline(lines, header);
  EXPECT_EQ(header.rfind("experiment ", 0), 0u) << header;
  int n = 0;
  for (std::string line; std::getline(lines, line); ++n) {
    EXPECT_NE(line.find(" ~"), std::string::npos) << line;  // the rough time
    EXPECT_GT(line.size(), 60u) << line;                    // a description beside the name
  }
  EXPECT_EQ(n, 9);
  EXPECT_NE(r.output.find("199 saccades"), std::string::npos) << r.output;
}

TEST(Cli, DurationsHelpNamesEachPlannersOwnSearch) {
  const std::string help = run("plan --help").output;
  EXPECT_EQ(help.find("default 30:20:210)"), std::string::npos) << help;
  EXPECT_NE(help.find("narx and physics bracket"), std::string::npos) << help;
}

// A sweep of a non-paradigm experiment tabulates its comparison rows: one '_' per run of punctuation in the columns
// (not accuracy_slope__azimuth__eq__6_), and the figures' titles are the properties as written, drawn without
// gnuplot's enhanced text (where _N is a subscript).
TEST(Cli, SweepColumnsAndTitlesKeepThePropertiesReadable) {
  const std::string dir = temp("sweep_columns"), spec = temp("sweep_columns.json");
  std::filesystem::remove_all(dir);
  std::ofstream(spec) << R"({"experiment": "stimulation-so", "planner": "linear", "grid": {"seed": [1, 2]}})";
  const CliRun r = run("sweep " + spec + " --out " + dir + " --local");
  ASSERT_EQ(r.status, 0) << r.output;
  std::string header;
  std::getline(std::ifstream(dir + "/sweep.csv") >> std::ws, header);
  EXPECT_NE(header.find(",SO_intercept_of_delta_r_x_on_r_z_002_Fig_S8,"), std::string::npos) << header;
  EXPECT_EQ(header.find("__"), std::string::npos) << header;
  const std::string gp = text_of(dir + "/figures/seed.gp");
  EXPECT_NE(gp.find("set termoption noenhanced"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set title 'SO: intercept of delta r_x on r_z (002 Fig. S8)'"), std::string::npos) << gp;
  EXPECT_TRUE(whole_png(dir + "/figures/seed.png"));
}

TEST(Cli, AtlasIsBuiltOnceIntoTheCacheAndWhatCannotBeBuiltIsRefused) {
  CliRun r = run("atlas --planner physics --grid 1,2 --threads 1");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("plan atlas of physics: 4 of 4 plans (1^2 starts x 2^2 goals"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("cached at "), std::string::npos) << r.output;
  r = run("atlas --planner physics --grid 1,2");  // found in the cache, not built again
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("building it"), std::string::npos) << r.output;
  r = run("atlas --grid 3");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("an atlas grid is START,GOAL nodes per axis (1..64 and 2..64), or off; got '3'"),
            std::string::npos)
      << r.output;
  r = run("atlas --planner linear --grid 1,2");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("the linear planner has no plan atlas"), std::string::npos) << r.output;
}

// `eyeplant identify --from-recording`: a recording of a robot whose plant differs (noise-free, 2 periods late) gives
// back a configuration that `--config` takes, with the robot's parameters, and the report names each (with
// --fit-eye-insertions the eye insertions' angles too, the insertions written on the globe); a recording too short is
// refused with the sentence and no file.
TEST(Cli, IdentifyFromRecordingWritesThePlantItFound) {
  const PlantParams nominal = default_plant_params();
  PlantPerturbation pert;
  pert.seed = 21, pert.relative = 0.05, pert.rest_length_cables = kCables;
  PlantParams robot = perturbed_plant(nominal, pert);
  robot.inertia(0) = nominal.inertia(0);  // I_x held by the fit: k, D, I_y and I_z themselves are found
  ExcitationDesign d;
  d.holds = 3, d.rest_ms = 100, d.motion_ms = 600;
  const std::string rec = temp("identify.csv"), out = temp("identified.json");
  std::filesystem::remove(out);
  write_recording(rec, excited(nominal, robot, d, 2), static_cast<std::size_t>(-1));
  const CliRun r = run("identify --from-recording " + rec + " --out " + out + " --max-latency 3");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("latency: 2 periods"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the inertia's scale held: I_x = "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rest_length_SO"), std::string::npos) << r.output;
  const PlantParams back = load_plant_config(out);
  // the recording's 12 significant digits limit what is found
  for (int p = 0; p < kFitParameters; ++p)
    EXPECT_NEAR(fit_parameter(back, p) / fit_parameter(robot, p), 1.0, 1e-5) << fit_parameter_name(p);
  EXPECT_EQ(back.inertia(0), nominal.inertia(0));  // held
  // held whole when asked
  ASSERT_EQ(run("identify --from-recording " + rec + " --out " + out + " --max-latency 3 --hold-inertia-shape").status,
            0);
  EXPECT_EQ(load_plant_config(out).inertia, nominal.inertia);
  // the eye insertions too: reported by their angles, and written on the globe where they were
  const CliRun eye =
      run("identify --from-recording " + rec + " --out " + out + " --max-latency 3 --fit-eye-insertions");
  ASSERT_EQ(eye.status, 0) << eye.output;
  EXPECT_NE(eye.output.find("eye_insertion_SO_azimuth"), std::string::npos) << eye.output;
  const PlantParams with_eye = load_plant_config(out);
  for (std::size_t m = 0; m < kCables; ++m)
    EXPECT_NEAR(with_eye.cables[m].eye_insertion.norm(), nominal.cables[m].eye_insertion.norm(), 1e-9) << m;

  ExcitationDesign brief = d;
  brief.holds = 1, brief.rest_ms = 20, brief.motion_ms = 100;
  write_recording(rec, excited(nominal, robot, brief, 0), static_cast<std::size_t>(-1));
  std::filesystem::remove(out);
  const CliRun bad = run("identify --from-recording " + rec + " --out " + out);
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.output.find("too short to identify the plant"), std::string::npos) << bad.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  std::filesystem::remove(rec);
}

// --figures png draws the PNGs alone, none no figure; the numbers are the same either way.
TEST(Cli, FiguresAreDrawnInTheFormatsAsked) {
  const std::string all = temp("figures_all"), png = temp("figures_png"), none = temp("figures_none");
  for (const std::string& d : {all, png, none}) std::filesystem::remove_all(d);
  ASSERT_EQ(run("experiment half-angle --out " + all).status, 0);
  const CliRun p = run("experiment half-angle --figures png --out " + png);
  ASSERT_EQ(p.status, 0) << p.output;
  EXPECT_TRUE(std::filesystem::exists(png + "/figures/half_angle.png"));
  EXPECT_FALSE(std::filesystem::exists(png + "/figures/half_angle.pdf"));
  EXPECT_EQ(text_of(png + "/figures/half_angle.png"), text_of(all + "/figures/half_angle.png"));
  const CliRun n = run("experiment half-angle --figures none --out " + none);
  ASSERT_EQ(n.status, 0) << n.output;
  EXPECT_FALSE(std::filesystem::exists(none + "/figures"));
  auto comparison = [](const std::string& d) {
    return nlohmann::json::parse(text_of(d + "/summary.json"))["comparison"];
  };
  EXPECT_EQ(comparison(none), comparison(all));
  const CliRun bad = run("experiment half-angle --figures pdf --out " + temp("figures_bad"));
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.output.find("--figures"), std::string::npos) << bad.output;
}

// Issue 33: a command's plan starts from the plan atlas its cache holds (`eyeplant atlas`), and says so, in its line
// and its JSON; it ends where the cold plan does (within the atlas tests' 10 ms).
TEST(Cli, APlanSaysWhetherItStartedFromTheCachesPlanAtlas) {
  const std::string cache = temp("atlas_cache");
  std::filesystem::remove_all(cache);
  const char* before = std::getenv("XDG_CACHE_HOME");
  const std::string saved = before ? before : "";
  setenv("XDG_CACHE_HOME", cache.c_str(), 1);
  const auto plan_json = [] {
    const CliRun r = run("plan --planner physics --goal-deg 12,-4 --json");
    EXPECT_EQ(r.status, 0) << r.output;
    const std::size_t line = r.output.rfind("\n{");  // the JSON is the last line; the log's lines come before it
    return nlohmann::json::parse(line == std::string::npos ? r.output : r.output.substr(line + 1));
  };
  const nlohmann::json cold = plan_json();
  EXPECT_FALSE(cold.at("warm_started").get<bool>());
  EXPECT_EQ(run("plan --planner physics --goal-deg 12,-4").output.find("from the plan atlas"), std::string::npos);
  const CliRun built = run("atlas --planner physics");
  ASSERT_EQ(built.status, 0) << built.output;
  const nlohmann::json warm = plan_json();
  EXPECT_TRUE(warm.at("warm_started").get<bool>());
  EXPECT_NEAR(warm.at("duration_ms").get<int>(), cold.at("duration_ms").get<int>(), 10);
  EXPECT_LT(warm.at("final_error_deg").get<double>(), 0.05);
  EXPECT_NE(run("plan --planner physics --goal-deg 12,-4").output.find("from the plan atlas"), std::string::npos);
  if (before)
    setenv("XDG_CACHE_HOME", saved.c_str(), 1);
  else
    unsetenv("XDG_CACHE_HOME");
}

// Inputs that say two things or nothing are refused with a sentence and exit 1, never read one way silently: a goal
// kind beside --goal-2d, a surrogate file that is not there, a goals file of a header alone (before any server is
// sought), a CSV header naming a column twice.
TEST(Cli, ContradictoryOrEmptyInputsAreRefusedWithASentence) {
  const std::string empty = temp("empty_goals.csv"), twice = temp("twice.csv");
  std::ofstream(empty) << "goal_az_deg,goal_el_deg\n";
  std::ofstream(twice) << "t_ms,u_IR,u_MR,u_SR,u_LR,u_IO,u_SO,u_IR\n0,1,1,1,1,1,1,1\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"plan --goal-2d 0,15 --goal 3d", "--goal-2d excludes --goal"},
      {"plan --planner linear --goal-deg 10,0 --surrogate " + temp("no_such_surrogate.json"),
       "--surrogate: File does not exist"},
      {"batch --goals " + empty + " --out " + temp("empty_batch") + " --domain 187 --discovery-timeout-s 1",
       "holds no goals (a header and no rows)"},
      {"simulate --commands " + twice + " --out " + temp("twice_out.csv"), "the header names the column 'u_IR' twice"}};
  for (const auto& [args, said] : cases) {
    const CliRun r = run(args);
    EXPECT_EQ(r.status, 1) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(said), std::string::npos) << args << "\n" << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(temp("empty_batch")));
}
