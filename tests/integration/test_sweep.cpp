// Sweeps and paradigm batches through the service as a user runs them: real servers and sweep processes over
// loopback DDS, one server killed and one sweep process killed midway, and every result held to what
// `eyeplant experiment` computes in one process.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "eyeplant/experiments/sweep_results.hpp"
#include "eyeplant/io/saccade_table.hpp"
#include "service_env.hpp"

using namespace eyeplant;
using eyeplant::test::Process;

namespace {
using Env = test::ServiceEnv;

// saccades.csv without the columns that name who planned it and how long it took
std::vector<std::string> table_without_timing(const std::string& dir) {
  std::ifstream in(dir + "/saccades.csv");
  std::vector<std::string> rows;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::stringstream cells(line);
    for (std::string x; std::getline(cells, x, ',');) c.push_back(x);
    c.resize(17);  // drop plan_time_ms and source
    std::string kept;
    for (const auto& x : c) kept += x + ",";
    rows.push_back(kept);
  }
  std::sort(rows.begin(), rows.end(),
            [](const std::string& a, const std::string& b) { return std::stoi(a) < std::stoi(b); });
  return rows;
}

std::vector<std::string> local_experiment(const std::string& name, const std::string& out,
                                          std::vector<std::string> extra) {
  std::vector<std::string> argv = {
      EYEPLANT_BIN, "experiment", name, "--planner", "narx", "--surrogate", EYEPLANT_TEST_SURROGATE, "--out", out};
  argv.insert(argv.end(), extra.begin(), extra.end());
  const auto [rc, log] = test::run(argv, out + ".log");
  EXPECT_EQ(rc, 0) << log;
  return table_without_timing(out);
}
}  // namespace

TEST(Sweep, PlantIndependentAndChainedParadigmsThroughTwoServersEqualTheExperiment) {
  const Env env("batch_paradigms", 122);
  auto s1 = env.server("s1");
  auto s2 = env.server("s2");
  for (const std::string name : {"zero-initial", "continuous"}) {
    const std::string out = env.dir + "/" + name + "-batch";
    const auto [rc, log] = test::run(env.client({"batch", "--experiment", name, "--planner", "narx", "--durations",
                                                 "51,90", "--out", out, "--in-flight", "16"}),
                                     out + ".log", std::chrono::seconds(300));
    ASSERT_EQ(rc, 0) << log;
    const std::vector<std::string> local =
        local_experiment(name, env.dir + "/" + name + "-local", {"--durations", "51,90"});
    const std::vector<std::string> remote = table_without_timing(out);
    ASSERT_EQ(remote.size(), name == "zero-initial" ? 199u : 298u);
    EXPECT_EQ(remote, local) << name;
    std::ifstream summary(out + "/summary.json");
    const auto j = nlohmann::json::parse(summary);
    if (name == "zero-initial") {
      EXPECT_EQ(j["batch"]["servers"].size(), 2u) << j["batch"].dump();  // spread over both
    }
  }
}

TEST(Sweep, TwoSweepProcessesShareTheCellsThroughALostServerAndAKilledSweep) {
  const Env env("sweep_shared", 123);
  auto s1 = env.server("s1");
  auto s2 = env.server("s2");
  const std::string spec = env.dir + "/spec.json", out = env.dir + "/sweep";
  std::ofstream(spec) << R"({"experiment": "targets-24", "planner": "narx", "fixed": {"durations": [51, 90]},
                             "grid": {"beta": [0.0068, 0.012], "weights.energy": [0.05, 0.2]}})";
  const auto sweep = [&](const std::string& tag) {
    return std::make_unique<Process>(
        env.client({"sweep", spec, "--out", out, "--parallel", "1", "--claim-timeout-s", "3"}),
        env.dir + "/" + tag + ".log");
  };
  auto a = sweep("a");
  auto b = sweep("b");
  const auto cells_done = [&] {
    int n = 0;
    if (std::filesystem::exists(out + "/cells"))
      for (const auto& d : std::filesystem::directory_iterator(out + "/cells"))
        n += std::filesystem::exists(d.path() / "done");
    return n;
  };
  // the cell process a holds (its claim file names it), once one cell is done
  const auto held_by_a = [&] {
    std::string cell;
    if (std::filesystem::exists(out + "/cells"))
      for (const auto& d : std::filesystem::directory_iterator(out + "/cells")) {
        std::ifstream claim(d.path() / "claim");
        std::string who;
        if (std::getline(claim, who) && who.size() > 0 && who.substr(who.rfind(':') + 1) == std::to_string(a->pid()))
          cell = d.path().filename().string();
      }
    return cell;
  };
  std::string orphan;
  ASSERT_TRUE(
      test::eventually([&] { return cells_done() >= 1 && !(orphan = held_by_a()).empty(); }, std::chrono::seconds(120)))
      << a->output() << b->output();
  s1->signal(SIGKILL);  // a server lost mid-sweep: its pending plans go to the other
  a->signal(SIGKILL);   // a sweep process killed with a cell claimed: taken over after the timeout
  a->wait(std::chrono::seconds(5));
  ASSERT_EQ(b->wait(std::chrono::seconds(240)), 0) << b->output();
  EXPECT_EQ(cells_done(), 4);
  EXPECT_TRUE(std::filesystem::exists(out + "/cells/" + orphan + "/done")) << "the killed process's cell " << orphan;
  EXPECT_EQ(b->output().find("done twice"), std::string::npos) << b->output();
  // a rerun finds every cell done and writes the sweep's files again
  auto c = sweep("c");
  ASSERT_EQ(c->wait(std::chrono::seconds(60)), 0) << c->output();
  EXPECT_NE(c->output().find("4 done already"), std::string::npos) << c->output();
  std::ifstream in(out + "/sweep.json");
  const auto j = nlohmann::json::parse(in);
  ASSERT_EQ(j["cells"].size(), 4u);
  for (const auto& cell : j["cells"]) {
    const std::string dir = out + "/cells/" + cell["cell"].get<std::string>();
    // every saccade once, and the cell's figures those of the same experiment in one process
    std::set<int> index;
    for (const SaccadeRow& r : read_saccade_table(dir))
      EXPECT_TRUE(index.insert(static_cast<int>(r.index)).second) << dir << " row " << r.index;
    EXPECT_EQ(index.size(), 24u) << dir;
    const double beta = cell["params"]["beta"], energy = cell["params"]["weights.energy"];
    const std::string local = env.dir + "/local-" + cell["cell"].get<std::string>();
    local_experiment(
        "targets-24", local,
        {"--durations", "51,90", "--beta", std::to_string(beta), "--weights", "energy=" + std::to_string(energy)});
    const Headlines remote = cell_headlines(dir), here = cell_headlines(local);
    ASSERT_EQ(remote.size(), here.size());
    // a paradigm's cell tabulates its own figures (docs/experiments.md "Sweeps"), not its comparison rows
    const auto settled = std::find_if(remote.begin(), remote.end(), [](const auto& h) { return h.first == "settled"; });
    ASSERT_NE(settled, remote.end()) << dir;
    EXPECT_LE(settled->second, 24.0) << dir;
    for (std::size_t k = 0; k < remote.size(); ++k)
      if (remote[k].first != "plan_time_ms_p50" && std::isfinite(here[k].second)) {
        EXPECT_NEAR(remote[k].second, here[k].second, 1e-9 * (1.0 + std::abs(here[k].second)))
            << dir << " " << remote[k].first;
      }
  }
  EXPECT_TRUE(std::filesystem::exists(out + "/sweep.csv"));
  EXPECT_TRUE(std::filesystem::exists(out + "/sweep.mat"));
  EXPECT_TRUE(std::filesystem::exists(out + "/figures/beta.gp"));
}

TEST(Sweep, AMalformedSpecIsRefusedBeforeAnyWork) {
  const Env env("sweep_refused", 124);
  const std::vector<std::pair<std::string, std::string>> bad = {
      {R"({"experiment": "zero-initial", "grid": {"weights.jerk": [1]}})", "unknown cost term in 'weights.jerk'"},
      {R"({"experiment": "zero-initial", "grid": {"plant.spindle_radius_m": [0.01, -1]}})",
       "'spindle_radius_m' must be a positive number"},
      {R"({"experiment": "zero-inital", "grid": {"beta": [0.01]}})", "unknown experiment 'zero-inital'"},
      {R"({"experiment": "zero-initial", "grid": {"speed": [1]}})", "unknown parameter 'speed'"},
      {R"({"experiment": "zero-initial", "grid": {"beta": [0.01]}, "cells": [{}]})", "either a \"grid\""},
      {R"({"experiment": "zero-initial", "grid": {"window": [0]}})", "window W must be 1 to 100"},
      {R"({"experiment": "zero-initial", "grid": {"goal": ["3d", "4d"]}})",
       "'goal' must be \"3d\" (the orientation) or \"2d\""},
      {R"({"experiment": "zero-initial", "grid": )", "not valid JSON"}};
  for (std::size_t i = 0; i < bad.size(); ++i) {
    const std::string spec = env.dir + "/bad" + std::to_string(i) + ".json", out = env.dir + "/out" + std::to_string(i);
    std::ofstream(spec) << bad[i].first;
    const auto [rc, log] =
        test::run(env.client({"sweep", spec, "--out", out, "--discovery-timeout-s", "0.5"}), out + ".log");
    EXPECT_EQ(rc, 1) << log;
    EXPECT_NE(log.find(bad[i].second), std::string::npos) << log;
    EXPECT_FALSE(std::filesystem::exists(out)) << "work started for " << bad[i].first;
  }
}

// Through the servers with none in the domain: the command's sentence and exit 1 (a worker thread's error, once).
TEST(Sweep, NoServerAnsweringIsASentenceAndExitOne) {
  const Env env("sweep_no_server", 186);
  const std::string spec = env.dir + "/spec.json", out = env.dir + "/out";
  std::ofstream(spec) << R"({"experiment": "targets-24", "planner": "linear", "grid": {"beta": [0.01, 0.02]}})";
  const auto [rc, log] =
      test::run(env.client({"sweep", spec, "--out", out, "--discovery-timeout-s", "0.5"}), out + ".log");
  EXPECT_EQ(rc, 1) << log;
  EXPECT_NE(log.find("no eyeplant server answered"), std::string::npos) << log;
}
