// `eyeplant plan`: plan one saccade, execute it on the physics and report what the physics did.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <optional>
#include <sstream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "eyeplant/common/printed.hpp"
#include "eyeplant/io/csv.hpp"
#include "eyeplant/io/plan_json.hpp"
#include "eyeplant/planners/planner_set.hpp"

namespace eyeplant::cli {

namespace {
struct PlanCmd {
  std::string planner = default_planner_name(), goal_deg, goal_2d, from_deg = "0,0", out, config, surrogate;
  bool json = false, remote = false, feedback_gains = false;
  int threads = 2;
  PlanOptions plan;
  client::RemoteOptions dds;
};

// The plan from a server: the same request, answered over DDS.
Saccade plan_remote(const PlanCmd& o, const PlanRequest& req) {
  const std::string plant = plant_for_request(o.config);
  client::RemoteClient c(o.dds);
  c.wait_for_servers();
  Saccade out;
  c.plan_all(
      {req}, o.planner, 1, [&](const client::RemotePlan& p) { out = p.saccade; }, {}, plant);
  return out;
}

void run(const PlanCmd& o) {
  if (o.goal_deg.empty() == o.goal_2d.empty())
    throw CLI::ValidationError("give one of --goal-deg AZ,EL or --goal-2d AZ,EL");
  PlanOptions plan = o.plan;
  if (!o.goal_2d.empty()) plan.goal = kGoalKindNames[static_cast<std::size_t>(GoalKind::Gaze)];
  PlanRequest req =
      plan_request_from(o.goal_2d.empty() ? o.goal_deg : o.goal_2d, o.from_deg, plan_base(plan),
                        plant_params_or_default(o.config).ranges, o.goal_2d.empty() ? "--goal-deg" : "--goal-2d");
  req.feedback_gains = o.feedback_gains;
  std::optional<SpareThreads> spare;  // before the planners that borrow from it
  std::optional<SpareThreads::Busy> busy;
  std::optional<PlannerSet> set;
  Saccade res;
  if (o.remote) {
    res = plan_remote(o, req);
  } else {
    // a second thread solves the duration the search will probably ask for next (the plan does not depend on it)
    spare.emplace(o.threads, o.threads - 1);
    ShootingOptions shooting;
    shooting.spare_threads = &*spare;
    set.emplace(
        plant_params_or_default(o.config), o.surrogate, [](const std::string& s) { spdlog::info("{}", s); }, shooting);
    // refuse a bad request before the surrogate is loaded (or trained)
    if (const std::string why = validate_request(set->model(), req); !why.empty())
      throw std::runtime_error("invalid_request: " + why);
    busy.emplace(*spare);  // this thread plans
    res = plan_and_execute(*set, o.planner, req);
  }
  const bool head = !o.remote && set->model().has_head();
  if (res.status == PlanStatus::InvalidRequest || res.status == PlanStatus::Unreachable)
    throw std::runtime_error(std::string(to_string(res.status)) + ": " + res.message);
  // what made the plan (a remote plan's surrogate is the server's: its hash is in `eyeplant status`)
  const std::string narx_hash = !o.remote && needs_surrogate(o.planner) ? surrogate_hash(set->surrogate()) : "";
  const nlohmann::json made_by =
      provenance_json(provenance(plant_params_or_default(o.config), o.planner, narx_hash, 0, req));
  if (!o.out.empty()) {
    write_trajectory_csv(o.out, res.execution.trajectory, 0.0, head);
    write_provenance_beside(o.out, made_by);
  }
  if (o.json) {
    nlohmann::json j = saccade_to_json(req, res, o.planner);
    j["provenance"] = made_by;
    if (!o.remote) j["warm_started"] = res.plan.warm_started;  // from the cache's plan atlas (a server's is not told)
    std::printf("%s\n", j.dump().c_str());
  } else {
    const SaccadeMetrics& m = res.execution.metrics;
    std::printf("%s plan from (%.2f, %.2f) to (%.2f, %.2f) deg: duration %d ms, planned in %.1f ms%s\n",
                o.planner.c_str(), printed(azimuth_deg(req.start), 2), printed(elevation_deg(req.start), 2),
                printed(azimuth_deg(req.goal), 2), printed(elevation_deg(req.goal), 2), res.plan.duration_ms,
                res.plan.plan_time_ms, res.plan.warm_started ? " from the plan atlas" : "");
    if (req.goal_kind == GoalKind::Gaze)
      std::printf("2D goal: end torsion %.3f deg chosen by the costs (fixation cost %.4f rad^2%s)\n",
                  printed(torsion_deg(res.plan.goal), 3), res.plan.costs[CostTerm::Fixation],
                  res.plan.torsion_sweep.empty()
                      ? ""
                      : (", " + std::to_string(res.plan.torsion_sweep.size()) + " torsions tried").c_str());
    std::printf(
        "physics: final error %.3f deg (3D %.3f deg), peak velocity %.0f deg/s, slack %s, %s (drift %.3f deg)\n",
        m.final_error_deg, m.final_rotation_error_deg, m.peak_velocity_deg_s, m.slack ? "yes" : "no",
        m.settles ? "settles" : "does not settle", m.drift_deg);
  }
  if (!res.ok()) throw std::runtime_error(res.message);
}
}  // namespace

void add_plan_command(CLI::App& app) {
  auto o = std::make_shared<PlanCmd>();
  auto* cmd = app.add_subcommand("plan", "Plan a saccade, execute it on the physics plant and report the physics");
  cmd->add_option("--planner", o->planner, planner_help())->capture_default_str();
  cmd->add_option("--surrogate", o->surrogate,
                  "surrogate model file (default: the plant's cached one, trained on first use)")
      ->check(CLI::ExistingFile);
  auto* goal =
      cmd->add_option("--goal-deg", o->goal_deg, "goal AZ,EL in deg (rightward and upward positive, zero torsion)");
  auto* goal_2d = cmd->add_option("--goal-2d", o->goal_2d,
                                  "a 2D goal AZ,EL in deg: the line of sight alone (as --goal-deg with --goal 2d)");
  goal->excludes(goal_2d);
  cmd->add_option("--from-deg", o->from_deg, "start AZ,EL in deg, at rest")->capture_default_str();
  add_plan_options(*cmd, o->plan);
  goal_2d->excludes(cmd->get_option("--goal"));  // it is --goal-deg with --goal 2d: a --goal beside it says twice
  cmd->add_option(
         "--threads", o->threads,
         "threads of a local plan: 2 solves the next candidate duration ahead (the plan does not depend on it)")
      ->capture_default_str()
      ->check(CLI::Range(1, 2));
  cmd->add_flag("--json", o->json, "print the plan as JSON (figures, weights, costs, commands)");
  cmd->add_flag("--feedback-gains", o->feedback_gains,
                "also the LQR feedback gains along the planned run (--json: feedback_gains, one 6 x 6 per command)");
  cmd->add_option("--out", o->out, "write the physics trajectory (simulate format)");
  cmd->add_flag("--remote", o->remote, "ask a server over DDS instead of planning in this process");
  add_dds_options(*cmd, o->dds);
  add_config_option(
      *cmd, o->config,
      "plant configuration (JSON, see `eyeplant config --print`); with --remote it is sent to the server");
  cmd->callback([o] { run(*o); });
}

}  // namespace eyeplant::cli
