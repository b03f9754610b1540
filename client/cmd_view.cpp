// `eyeplant view`: the live 3D view of the eye and its cables in a browser (003 section 5.2's RViz viewer, without
// ROS): a replay of a trajectory file or of a plan, or the live states of the robot bridge and the step sessions.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <cstdlib>
#include <optional>

#include "cli_common.hpp"
#include "commands.hpp"
#include "eyeplant/common/data_dir.hpp"
#include "eyeplant/io/csv.hpp"
#include "eyeplant/io/view_scene.hpp"
#include "eyeplant/planners/planner_set.hpp"
#include "view/live_feed.hpp"
#include "view/view_server.hpp"

namespace eyeplant::cli {

namespace {
struct ViewCmd {
  std::string trajectory, goal_deg, from_deg = "0,0", planner = default_planner_name(), surrogate, config;
  bool live = false;
  PlanOptions plan;
  client::RemoteOptions dds;
  view::ViewOptions server;
};

std::string typed(nlohmann::json j, const char* type) {
  j["type"] = type;
  return j.dump();
}

view::ViewContent replay(const PlantModel& model, const std::vector<Sample>& samples, const std::vector<Vec6>& commands,
                         bool tensions) {
  const ViewReplay r = view_replay(model, samples, commands, tensions);
  return {typed(r.scene, "scene"), typed({{"frames", r.frames}}, "frames"), nullptr};
}

// The page's files: beside the program (share/eyeplant/view), three.js from Debian's libjs-three.
void locate_files(view::ViewOptions& o) {
  o.web_dir = shared_data_dir() / "view";
  const char* three = std::getenv("EYEPLANT_THREE_JS");
  o.three_js = three && *three ? three : EYEPLANT_THREE_JS;
  if (shared_data_dir().empty() || !std::filesystem::exists(o.web_dir / "index.html"))
    throw std::runtime_error("the view's page is not installed beside this program (share/eyeplant/view/index.html)");
  if (!std::filesystem::exists(o.three_js))
    throw std::runtime_error("three.js is not at " + o.three_js.string() +
                             ": install the Debian package libjs-three (or set EYEPLANT_THREE_JS)");
}

void run(ViewCmd o) {
  if (int(!o.trajectory.empty()) + int(!o.goal_deg.empty()) + int(o.live) != 1)
    throw CLI::ValidationError("give one of --trajectory FILE, --goal-deg AZ,EL (a plan) or --live");
  locate_files(o.server);
  const PlantParams params = plant_params_or_default(o.config);
  const PlantModel model(params);
  view::ViewContent content;
  std::optional<view::LiveFeed> feed;
  std::string what;
  if (!o.trajectory.empty()) {
    const TrajectoryFile t = read_trajectory_csv(o.trajectory);
    content = replay(model, t.samples, t.commands, t.has_tensions);
    what = "a replay of " + o.trajectory + " (" + counted(t.samples.size(), "state") + ")";
  } else if (!o.goal_deg.empty()) {
    const PlanRequest req = plan_request_from(o.goal_deg, o.from_deg, plan_base(o.plan), params.ranges);
    PlannerSet set(params, o.surrogate, [](const std::string& s) { spdlog::info("{}", s); });
    if (const std::string why = validate_request(set.model(), req); !why.empty())
      throw std::runtime_error("invalid_request: " + why);
    const Saccade s = plan_and_execute(set, o.planner, req);
    if (s.execution.trajectory.samples.empty())
      throw std::runtime_error(std::string(to_string(s.status)) + ": " + s.message);
    content = replay(model, s.execution.trajectory.samples, s.driving_commands(), true);
    what = "a replay of the " + o.planner + " plan to " + o.goal_deg + " deg (" +
           (s.ok() ? std::to_string(s.plan.duration_ms) + " ms" : std::string(to_string(s.status)) + ": " + s.message) +
           ")";
  } else {
    feed.emplace(model, o.dds.domain, o.dds.dds_config);
    nlohmann::json scene = view_scene(model, 10.0, std::nullopt);
    scene["live"] = true;
    content = {typed(scene, "scene"), "", &*feed};
    what = "the live states of domain " + std::to_string(o.dds.domain) + " (robot eye_state, step sessions)";
  }
  view::ViewServer server(o.server, std::move(content));
  std::printf("eyeplant view: http://127.0.0.1:%d/ shows %s; Ctrl-C stops\n", server.port(), what.c_str());
  std::fflush(stdout);
  server.run();
  std::printf("eyeplant view: stopped after %s\n", counted(server.pages_served(), "page").c_str());
}
}  // namespace

void add_view_command(CLI::App& app) {
  auto o = std::make_shared<ViewCmd>();
  auto* cmd = app.add_subcommand(
      "view", "Show the eye and its cables in 3D in a browser: a trajectory, a plan, or live states");
  cmd->add_option("--trajectory", o->trajectory,
                  "replay a trajectory file (as simulate, plan, execute or an experiment write it)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--goal-deg", o->goal_deg, "plan a saccade to AZ,EL deg, execute it on the physics and replay it");
  cmd->add_option("--from-deg", o->from_deg, "the plan's start AZ,EL in deg")->capture_default_str();
  cmd->add_option("--planner", o->planner, "the plan's planner: " + planner_help())->capture_default_str();
  cmd->add_option("--surrogate", o->surrogate, "the narx planner's surrogate file (default: the plant's cached one)")
      ->check(CLI::ExistingFile);
  add_plan_options(*cmd, o->plan);
  cmd->add_flag("--live", o->live, "follow the robot bridge's eye_state and every step session in the DDS domain");
  add_dds_options(*cmd, o->dds);
  cmd->add_option("--port", o->server.port, "HTTP port on 127.0.0.1 (0: any free one)")
      ->capture_default_str()
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--rate", o->server.rate_hz, "live states sent to a page per second, at most")
      ->capture_default_str()
      ->check(positive());
  add_config_option(*cmd, o->config);
  cmd->callback([o] { run(*o); });
}

}  // namespace eyeplant::cli
