// `eyeplant atlas`: builds the plan atlas of a nonlinear planner on this machine's cache (planners/atlas/), where every
// command, Python and a server of the same plant and options find it; their plans then start from it.
#include <spdlog/spdlog.h>

#include <cstdio>

#include "cli_common.hpp"
#include "commands.hpp"
#include "eyeplant/planners/planner_set.hpp"

namespace eyeplant::cli {

namespace {
struct AtlasCmd {
  std::string planner = "physics", grid = "5,9", config, surrogate;
  int threads = 2;
};

void run(const AtlasCmd& o) {
  const PlannerKind kind = planner_kind_or_throw(o.planner);
  const std::optional<AtlasGrid> grid = atlas_grid(o.grid);
  if (!grid) throw std::invalid_argument("--grid off builds nothing");
  PlannerSet set(plant_params_or_default(o.config), o.surrogate, [](const std::string& s) { spdlog::info("{}", s); });
  const PlanAtlas& a = set.prepare_atlas(kind, *grid, o.threads);
  std::printf("plan atlas of %s: %d of %zu plans (%d^2 starts x %d^2 goals over +-%.2f rad/2), built in %.1f s\n",
              o.planner.c_str(), a.solved(), a.nodes().size(), a.grid().start_nodes, a.grid().goal_nodes, a.range(),
              a.build_seconds());
  std::printf("cached at %s\n",
              cached_atlas_path(dynamic_cast<const ShootingPlanner&>(set.planner(kind)), *grid).string().c_str());
}
}  // namespace

void add_atlas_command(CLI::App& app) {
  auto o = std::make_shared<AtlasCmd>();
  auto* cmd = app.add_subcommand("atlas",
                                 "Build (or find) the plan atlas of a nonlinear planner in this machine's cache: "
                                 "solved plans its plans start from");
  cmd->add_option("--planner", o->planner, "narx or physics")->capture_default_str();
  cmd->add_option(
         "--grid", o->grid,
         "START,GOAL nodes per axis over the goal range (the first plan of a command or of Python takes 5,9's)")
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "threads that plan the nodes")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_option("--surrogate", o->surrogate, "the narx planner's surrogate file (default: the plant's cached one)")
      ->check(CLI::ExistingFile);
  add_config_option(*cmd, o->config);
  cmd->callback([o] { run(*o); });
}

}  // namespace eyeplant::cli
