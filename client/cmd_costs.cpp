// `eyeplant costs`: the cost table (planners/cost_table.cpp) as every layer reads it: each term's name (the key of
// --weights, JSON and the wire), its weight's symbol, its source in the seeds, what it measures, its default
// weight per planner and why. `--markdown` prints docs/model.md's table, which a test holds to this output.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "eyeplant/planners/cost_table.hpp"

namespace eyeplant::cli {

namespace {
struct CostsCmd {
  bool json = false, markdown = false;
};

// A table cell: a '|' inside it is escaped.
std::string cell(std::string_view text) {
  std::string s;
  for (char c : text) s += c == '|' ? std::string("\\|") : std::string(1, c);
  return s;
}

std::string weight(double w) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", w);
  return buf;
}

void run(const CostsCmd& o) {
  if (o.json) {
    nlohmann::json j = nlohmann::json::array();
    for (const CostTermSpec& t : cost_terms()) {
      nlohmann::json defaults;
      for (int p = 0; p < kPlannerKinds; ++p) defaults[std::string(kPlanners[p].name)] = t.default_weight[p];
      j.push_back({{"name", t.name},
                   {"symbol", t.symbol},
                   {"source", t.source},
                   {"measures", t.measures},
                   {"default_weight", defaults},
                   {"gaze_goals_only", t.gaze_goals_only},
                   {"why", t.why}});
    }
    nlohmann::json windows;
    for (const PlannerTraits& p : kPlanners) windows[std::string(p.name)] = default_weights(p.kind).window;
    std::printf("%s\n",
                nlohmann::json({{"terms", j}, {"beta_per_ms", kDefaultBeta}, {"window", windows}}).dump(2).c_str());
    return;
  }
  if (o.markdown) {
    std::printf("| term | weight | source | measures |");
    for (const PlannerTraits& p : kPlanners) std::printf(" %s |", std::string(p.name).c_str());
    std::printf(" why these defaults |\n| --- | --- | --- | --- |");
    for (int p = 0; p < kPlannerKinds; ++p) std::printf(" --- |");
    std::printf(" --- |\n");
    for (const CostTermSpec& t : cost_terms()) {
      std::printf("| `%s` | %s | %s | %s |", std::string(t.name).c_str(), std::string(t.symbol).c_str(),
                  std::string(t.source).c_str(), cell(t.measures).c_str());
      for (double w : t.default_weight) std::printf(" %s |", weight(w).c_str());
      std::printf(" %s |\n", cell(t.why).c_str());
    }
    return;
  }
  std::printf("%-12s %-12s %-24s", "term", "weight", "source");
  for (const PlannerTraits& p : kPlanners) std::printf(" %8s", std::string(p.name).c_str());
  std::printf("\n");
  for (const CostTermSpec& t : cost_terms()) {
    std::printf("%-12s %-12s %-24s", std::string(t.name).c_str(), std::string(t.symbol).c_str(),
                std::string(t.source).c_str());
    for (double w : t.default_weight) std::printf(" %8s", weight(w).c_str());
    std::printf("\n    %s%s\n", std::string(t.measures).c_str(),
                t.gaze_goals_only ? "; a 2D goal's only (--goal-2d): 0 for a 3D goal" : "");
  }
  std::printf("beta %.6g per ms (--beta), for every planner; window W (--window), samples of the planner's grid:",
              kDefaultBeta);
  for (const PlannerTraits& p : kPlanners)
    std::printf(" %s %d%s", std::string(p.name).c_str(), default_weights(p.kind).window,
                &p == &kPlanners.back() ? "\n" : ",");
}
}  // namespace

void add_costs_command(CLI::App& app) {
  auto o = std::make_shared<CostsCmd>();
  auto* cmd = app.add_subcommand(
      "costs", "List the cost terms, their default weights per planner and where the seeds define them");
  auto* json = cmd->add_flag("--json", o->json, "as JSON");
  cmd->add_flag("--markdown", o->markdown, "as docs/model.md's table")->excludes(json);
  cmd->callback([o] { run(*o); });
}

}  // namespace eyeplant::cli
