// `eyeplant execute`: a server's plan streamed to a robot eye through the bridge at 1 kHz on the plan's clock,
// the measured state recorded, and planned against measured printed; or a whole paradigm on the robot.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "cli_common.hpp"
#include "commands.hpp"
#include "controller/robot_run.hpp"
#include "eyeplant/analysis/saccade_measures.hpp"
#include "eyeplant/analysis/velocity_filter.hpp"
#include "eyeplant/common/rotation.hpp"
#include "eyeplant/experiments/experiment_run.hpp"
#include "eyeplant/io/csv.hpp"
#include "eyeplant/io/experiment_json.hpp"

namespace eyeplant::cli {

namespace {
struct ExecuteCmd {
  std::string goal_deg, from_deg = "0,0", planner = default_planner_name(), out, experiment, out_dir, config;
  int settle_ms = 500, bridge_timeout_ms = 10000;
  int filter_window = 21, filter_order = 3;  // 21 ms, cubic: see docs/experiments.md, "Measured data"
  PlanOptions plan;
  unsigned seed = 1;
  bool json = false, stream = false;
  bool feedback = false, closed_loop = false;  // --closed-loop: --feedback and --corrections 3
  int corrections = 0;
  bool corrections_given = false;  // --corrections named (then --closed-loop keeps its number, 0 included)
  double correction_threshold_deg = 0.2;
  client::RemoteOptions dds;
};

// Each corrective saccade aims the model where the robot's error lands it on the goal (saccadic adaptation corrects
// its aim so): the robot took the model's `end` to `landed`, so the aim that lands on `goal` is end o landed^-1 o goal.
Vec3 corrected_aim(const Vec3& end, const Vec3& landed, const Vec3& goal) {
  return rvec_compose(end, rvec_compose(rvec_inverse(landed), goal));
}

nlohmann::json pct(const controller::Percentiles& p) { return {{"p50", p.p50}, {"p99", p.p99}, {"max", p.max}}; }

// The physics run the server made of the plan, against the robot's run of it.
nlohmann::json report(const PlanRequest& req, const Saccade& planned_run, const controller::RobotRun& run) {
  const Plan& plan = planned_run.plan;
  const Trajectory& on_robot = run.execution.trajectory;
  const SaccadeMeasures planned = measure_saccade(planned_run.execution.trajectory.samples),
                        measured = measure_saccade(on_robot.samples);
  const SaccadeMetrics& pm = planned_run.execution.metrics;
  const SaccadeMetrics& mm = run.execution.metrics;
  return {{"goal_deg", {azimuth_deg(req.goal), elevation_deg(req.goal)}},
          {"from_deg", {azimuth_deg(req.start), elevation_deg(req.start)}},
          {"planned",
           {{"duration_ms", plan.duration_ms},
            {"final_error_deg", pm.final_error_deg},
            {"peak_velocity_deg_s", pm.peak_velocity_deg_s},
            {"saccade_duration_ms", planned.duration_ms},
            {"slack_samples", pm.slack_samples}}},
          {"measured",
           {{"final_error_deg", mm.final_error_deg},
            {"peak_velocity_deg_s", mm.peak_velocity_deg_s},
            {"saccade_duration_ms", measured.duration_ms},
            {"slack_samples", mm.slack_samples},
            {"settles", mm.settles},
            {"start_error_deg", run.start_error_deg},
            {"end_vs_plan_deg",
             rotation_between_deg(on_robot.samples.back().r, planned_run.execution.trajectory.samples.back().r)}}},
          {"stream",
           {{"delivery", run.stream.delivery},
            {"commands_sent", run.stream.commands_sent},
            {"commands_missed", run.stream.commands_missed},
            {"states_missed", run.stream.states_missed},
            {"robot_latency_us", pct(run.stream.robot_latency_us)},
            {"loop_latency_us", pct(run.stream.loop_latency_us)},
            {"send_jitter_us", pct(run.stream.send_jitter_us)},
            {"bridge_jitter_us", pct(run.stream.bridge_jitter_us)}}}};
}

void print_report(const nlohmann::json& j) {
  const auto& p = j["planned"];
  const auto& m = j["measured"];
  const auto& s = j["stream"];
  std::printf("%-22s %12s %12s\n", "", "planned", "measured");
  std::printf("%-22s %12.3f %12.3f\n", "end-point error (deg)", p["final_error_deg"].get<double>(),
              m["final_error_deg"].get<double>());
  std::printf("%-22s %12.0f %12.0f\n", "peak velocity (deg/s)", p["peak_velocity_deg_s"].get<double>(),
              m["peak_velocity_deg_s"].get<double>());
  std::printf("%-22s %12.0f %12.0f\n", "duration (ms, 10 %)", p["saccade_duration_ms"].get<double>(),
              m["saccade_duration_ms"].get<double>());
  std::printf("%-22s %12d %12d\n", "slack samples", p["slack_samples"].get<int>(), m["slack_samples"].get<int>());
  std::printf("measured end against the planned end: %.4f deg; start off by %.4f deg\n",
              m["end_vs_plan_deg"].get<double>(), m["start_error_deg"].get<double>());
  if (s["delivery"] == "trajectory") {
    std::printf(
        "trajectory: %zu points, every one applied on the bridge's clock (a serial robot's own); %zu states missed on "
        "the way back\n",
        s["commands_sent"].get<std::size_t>(), s["states_missed"].get<std::size_t>());
    return;
  }
  std::printf(
      "stream: %zu commands, %zu missed, %zu states missed; latency to the robot p50 %.0f us p99 %.0f us, round trip "
      "p50 %.0f us p99 %.0f us\n",
      s["commands_sent"].get<std::size_t>(), s["commands_missed"].get<std::size_t>(),
      s["states_missed"].get<std::size_t>(), s["robot_latency_us"]["p50"].get<double>(),
      s["robot_latency_us"]["p99"].get<double>(), s["loop_latency_us"]["p50"].get<double>(),
      s["loop_latency_us"]["p99"].get<double>());
}

// What closed the loop on one saccade: whether it ran with feedback, and each corrective saccade's aim, amplitude
// and the misses before and after it: where the eye came to rest (resting_orientation) against the goal as the
// primary chose it (a 2D goal's torsion included), the measure execute decides the corrections by.
nlohmann::json closed_loop_json(const Saccade& s) {
  const Vec3 goal = s.plan.goal;
  double miss = rotation_between_deg(resting_orientation(s.execution.trajectory.samples), goal);
  const double primary_miss = miss;
  nlohmann::json k = nlohmann::json::array();
  for (std::size_t n = 0; n < s.corrections.size(); ++n) {
    const CorrectiveSaccade& c = s.corrections[n];
    const Vec3 landed = resting_orientation(c.saccade.execution.trajectory.samples);
    const double before = std::exchange(miss, rotation_between_deg(landed, goal));
    k.push_back({{"n", n + 1},
                 {"aim_deg", {azimuth_deg(c.request.goal), elevation_deg(c.request.goal)}},
                 {"miss_before_deg", before},
                 {"miss_after_deg", miss},
                 {"amplitude_deg", rotation_between_deg(c.request.start, landed)},
                 {"peak_velocity_deg_s", c.saccade.execution.metrics.peak_velocity_deg_s},
                 {"duration_ms", c.saccade.plan.duration_ms},
                 {"feedback", c.saccade.execution.feedback}});
  }
  return {{"primary_feedback", s.execution.feedback},
          {"primary_miss_deg", primary_miss},
          {"final_miss_deg", miss},
          {"corrections", k}};
}

void print_closed_loop(const nlohmann::json& c) {
  std::printf("primary saccade%s: %.3f deg off the goal\n", c["primary_feedback"].get<bool>() ? " (with feedback)" : "",
              c["primary_miss_deg"].get<double>());
  for (const auto& x : c["corrections"])
    std::printf("corrective saccade %d%s: %.3f deg, %d ms, then %.3f deg off\n", x["n"].get<int>(),
                x["feedback"].get<bool>() ? " (with feedback)" : "", x["amplitude_deg"].get<double>(),
                x["duration_ms"].get<int>(), x["miss_after_deg"].get<double>());
}

// The paradigm's corrective saccades as its analysis counts them (summary.json, "corrective_saccades").
void print_corrective(const nlohmann::json& summary) {
  const nlohmann::json& c = summary["corrective_saccades"];
  auto deg = [](const nlohmann::json& v) { return v.is_number() ? v.get<double>() : std::nan(""); };
  std::printf(
      "%d primary and %d corrective saccades (%.2f per primary, at most %d; %d with feedback); at rest off the goal "
      "(azimuth, elevation): primaries p50 %.3f max %.3f deg, after the corrections p50 %.3f max %.3f deg\n",
      c["primary_saccades"].get<int>(), c["corrective_saccades"].get<int>(), c["per_primary"]["mean"].get<double>(),
      c["per_primary"]["max"].get<int>(), c["saccades_with_feedback"].get<int>(), deg(c["primary_error_deg"]["p50"]),
      deg(c["primary_error_deg"]["max"]), deg(c["final_error_deg"]["p50"]), deg(c["final_error_deg"]["max"]));
}

void run(ExecuteCmd o) {
  if (o.closed_loop) {
    o.feedback = true;
    if (!o.corrections_given) o.corrections = 3;
  }
  if (o.feedback && o.stream)
    throw std::invalid_argument("--feedback plays each plan as a trajectory: not with --stream");
  if (o.goal_deg.empty() == o.experiment.empty()) throw std::runtime_error("give either --goal-deg or --experiment");
  if (const std::string why = velocity_filter_violation({o.filter_window, o.filter_order}); !why.empty())
    throw std::invalid_argument(why);
  const PlantParams plant = plant_params_or_default(o.config);  // the model planned on (the robot's, once identified)
  const std::string plant_json = plant_for_request(o.config);   // empty: the server's own plant
  client::RemoteClient server(o.dds);
  controller::RobotStream robot(o.dds.domain, o.dds.dds_config);  // shares the client's DDS domain
  server.wait_for_servers();
  const wire::RobotStatusInfo st = robot.wait_for_bridge(std::chrono::milliseconds(o.bridge_timeout_ms));
  if (st.mode == RobotMode::Estop || st.mode == RobotMode::Fault)
    throw std::runtime_error("the bridge " + st.bridge_id + " is in " + robot_mode_name(st.mode) +
                             (st.fault.empty() ? "" : ": " + st.fault) + "; reset it first");
  spdlog::info("bridge {} on robot {} at {} Hz", st.bridge_id, st.robot, st.rate_hz);

  // the server's gains along its plan (on the plant it planned for) when the bridge is to correct it
  auto plan_one = [&](PlanRequest req) {
    req.feedback_gains = o.feedback;
    Saccade out;
    server.plan_all(
        {req}, o.planner, 1, [&](const client::RemotePlan& p) { out = p.saccade; }, {}, plant_json);
    return out;
  };
  auto play = [&](const PlanRequest& req, const Saccade& planned, int settle_ms) {
    const auto fb = o.feedback ? tracking_points(planned) : std::vector<TrackingPoint>{};
    return controller::run_on_robot(robot, req, planned.plan, settle_ms,
                                    o.stream ? controller::Delivery::Stream : controller::Delivery::Trajectory, fb);
  };
  // the server's plan, joined with the robot's run of it (what is analysed from here on), then the corrections
  auto execute_one = [&](const PlanRequest& req, nlohmann::json* out) {
    const Saccade planned = plan_one(req);
    if (!planned.ok()) return planned;
    controller::RobotRun run = play(req, planned, o.settle_ms);
    if (out) *out = report(req, planned, run);
    Saccade primary = join(planned.plan, std::move(run.execution));
    const Vec3 goal = primary.plan.goal;  // a 2D goal's at the torsion the primary chose
    Vec3 end = goal, landed = resting_orientation(primary.execution.trajectory.samples);
    for (int n = 1; n <= o.corrections && rotation_between_deg(landed, goal) > o.correction_threshold_deg; ++n) {
      PlanRequest r = req;
      r.start = end;  // where the motors hold the model's eye
      r.goal = corrected_aim(end, landed, goal);
      r.goal_kind = GoalKind::Orientation;
      const Saccade p = plan_one(r);
      if (!p.ok()) {
        spdlog::warn("corrective saccade {} not planned: {}", n, p.message);
        break;
      }
      controller::RobotRun kr = play(r, p, 50);  // the eye is at rest where the last one left it
      r.start = landed;                          // saccades.csv: from where the eye was
      landed = resting_orientation(kr.execution.trajectory.samples);
      end = p.plan.goal;
      primary.corrections.push_back({r, join(p.plan, std::move(kr.execution))});
    }
    return primary;
  };

  if (!o.experiment.empty()) {
    // the same paradigm code as `eyeplant experiment`, one saccade after another on the robot
    struct OnRobot final : SaccadeService {
      std::function<Saccade(std::size_t, const PlanRequest&)> one;
      std::string source;
      void run(const std::vector<PlanRequest>& requests, const Done& done) override {
        for (std::size_t i = 0; i < requests.size(); ++i) done(i, one(i, requests[i]), source);
      }
    } service;
    service.one = [&](std::size_t, const PlanRequest& r) { return execute_one(r, nullptr); };
    service.source = "robot:" + st.robot;
    if (!is_paradigm(o.experiment))
      throw std::invalid_argument("execute runs the paradigms on a robot: " + o.experiment + " is none");
    ExperimentSetup setup;
    setup.name = o.experiment;
    setup.seed = o.seed;
    setup.out = o.out_dir.empty() ? "robot-" + o.experiment : o.out_dir;
    setup.base = plan_base(o.plan);
    setup.plant = plant;
    setup.provenance = provenance(plant, o.planner, "", o.seed, setup.base);
    setup.provenance.robot = st.robot;
    setup.measured_filter = {o.filter_window, o.filter_order};
    const ExperimentResult result = run_experiment(
        setup, &service, {}, [&](std::size_t i, const std::string& name, const Saccade* r, const std::string&) {
          if (r)
            spdlog::info("[{}] {}: {}, error {:.3f} deg on the robot", i + 1, name, to_string(r->status),
                         r->execution.metrics.final_error_deg);
        });
    write_experiment_report(setup.out, result);
    const nlohmann::json summary = experiment_summary_json(result, result.provenance);
    print_comparison(result.comparison);
    print_corrective(summary);
    std::printf("\n%zu of %zu saccades executed on the robot; results in %s\n",
                std::get<SaccadeAnalysis>(result.data).saccades, result.planned, setup.out.c_str());
    return;
  }
  const PlanRequest req = plan_request_from(o.goal_deg, o.from_deg, plan_base(o.plan), plant.ranges);
  nlohmann::json j;
  const Saccade res = execute_one(req, &j);
  if (!res.ok()) throw std::runtime_error(std::string(to_string(res.status)) + ": " + res.message);
  j["closed_loop"] = closed_loop_json(res);
  if (!o.out.empty()) {
    write_trajectory_csv(o.out, res.execution.trajectory, 0.0, false, res.driving_commands());
    write_provenance_beside(o.out, provenance_json(provenance(plant, o.planner, "", 0, req)));
  }
  if (o.json)
    std::printf("%s\n", j.dump().c_str());
  else
    print_report(j);
  if (!o.json && (o.feedback || o.corrections > 0)) print_closed_loop(j["closed_loop"]);
}
}  // namespace

void add_execute_command(CLI::App& app) {
  auto o = std::make_shared<ExecuteCmd>();
  auto* cmd = app.add_subcommand(
      "execute", "Plan on a server and execute on the robot through the bridge; planned against measured");
  cmd->add_option("--goal-deg", o->goal_deg, "goal AZ,EL in deg (rightward and upward positive)");
  cmd->add_option("--from-deg", o->from_deg, "start AZ,EL in deg: the robot is brought to rest there first")
      ->capture_default_str();
  cmd->add_option("--experiment", o->experiment, "a paradigm on the robot instead (see `eyeplant experiment list`)");
  cmd->add_option("--out-dir", o->out_dir, "the paradigm's results (default robot-NAME; an existing one is resumed)");
  cmd->add_option("--seed", o->seed, "seed of the paradigm's goals")->capture_default_str();
  cmd->add_option("--planner", o->planner, planner_help())->capture_default_str();
  add_plan_options(*cmd, o->plan);
  cmd->add_option("--settle-ms", o->settle_ms, "time at the start's pretension before the plan")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--bridge-timeout-ms", o->bridge_timeout_ms, "how long to wait for a bridge")->capture_default_str();
  cmd->add_option("--out", o->out, "write the measured trajectory (simulate format, with the applied motor angles)");
  cmd->add_flag("--json", o->json, "print planned against measured as JSON");
  cmd->add_flag("--feedback", o->feedback,
                "the bridge corrects each plan by the LQR gains along it (docs/service.md, \"Closed loop\")");
  cmd->add_option("--corrections", o->corrections,
                  "up to N corrective saccades after the hold while the end misses by more than the threshold")
      ->capture_default_str()
      ->check(CLI::Range(0, 10))
      ->each([o](const std::string&) { o->corrections_given = true; });
  cmd->add_option("--correction-threshold-deg", o->correction_threshold_deg,
                  "a miss larger than this brings a corrective saccade")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 10.0));
  cmd->add_flag("--closed-loop", o->closed_loop, "--feedback and --corrections 3 (or the --corrections given)");
  cmd->add_flag("--stream", o->stream,
                "stream the commands at 1 kHz from this process's clock instead of sending each plan as one trajectory "
                "the bridge plays on its own");
  cmd->add_option("--filter-window", o->filter_window,
                  "--experiment: the Savitzky-Golay window (samples, odd; 0 = off) through which the analyses see the "
                  "measured samples")
      ->capture_default_str();
  cmd->add_option("--filter-order", o->filter_order, "--experiment: the filter's polynomial order")
      ->capture_default_str();
  add_config_option(*cmd, o->config,
                    "the plant planned on (JSON, as `eyeplant config --print`; e.g. `eyeplant identify`'s): sent to "
                    "the server, which trains its surrogate for it on demand");
  add_dds_options(*cmd, o->dds);
  cmd->callback([o] { run(*o); });
}

}  // namespace eyeplant::cli
