// `eyeplant execute`: a server's plan streamed to a robot eye through the bridge at 1 kHz on the plan's clock,
// the measured state recorded, and planned against measured printed; or a whole paradigm on the robot.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <map>

#include "analysis/velocity_filter.hpp"
#include "bridge/robot_run.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "common/atomic_file.hpp"
#include "common/rotation.hpp"
#include "experiments/experiment_run.hpp"
#include "io/csv.hpp"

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

// A saccade on the robot with what closed the loop on it: the primary, then each corrective saccade.
struct Correction {
  int n = 0;                                           // 1, 2, ...
  Vec3 start, aim;                                     // the model's: where it holds the eye, where the correction aims
  double miss_before_deg = 0.0, miss_after_deg = 0.0;  // the measured end against the goal
  double amplitude_deg = 0.0, peak_velocity_deg_s = 0.0;
  int duration_ms = 0;
  bool feedback = false;  // the bridge corrected its points
};
struct ClosedLoopRun {
  Saccade primary;
  bool primary_feedback = false;
  double primary_miss_deg = 0.0, final_miss_deg = 0.0;
  std::vector<Correction> corrections;
};

// Where the eye came to rest: the mean of the run's last 20 samples (at the end of the hold; a single noisy sample
// of a coil-like sensor would decide a correction on its noise).
Vec3 landed_at(const Execution& e) {
  const auto& s = e.trajectory.samples;
  const std::size_t n = std::min<std::size_t>(20, s.size());
  Vec3 sum = Vec3::Zero();
  for (std::size_t k = s.size() - n; k < s.size(); ++k) sum += s[k].r;
  return sum / static_cast<double>(n);
}

// Each corrective saccade aims the model where the robot's error lands it on the goal (saccadic adaptation corrects
// its aim so): the robot took the model's `end` to `landed`, so the aim that lands on `goal` is end o landed^-1 o goal.
Vec3 corrected_aim(const Vec3& end, const Vec3& landed, const Vec3& goal) {
  return rvec_compose(end, rvec_compose(rvec_inverse(landed), goal));
}

nlohmann::json pct(const bridge::Percentiles& p) { return {{"p50", p.p50}, {"p99", p.p99}, {"max", p.max}}; }

// The physics run the server made of the plan, against the robot's run of it.
nlohmann::json report(const PlanRequest& req, const Saccade& planned_run, const bridge::RobotRun& run) {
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

nlohmann::json closed_loop_json(const ClosedLoopRun& c) {
  nlohmann::json k = nlohmann::json::array();
  for (const Correction& x : c.corrections)
    k.push_back({{"n", x.n},
                 {"aim_deg", {azimuth_deg(x.aim), elevation_deg(x.aim)}},
                 {"miss_before_deg", x.miss_before_deg},
                 {"miss_after_deg", x.miss_after_deg},
                 {"amplitude_deg", x.amplitude_deg},
                 {"peak_velocity_deg_s", x.peak_velocity_deg_s},
                 {"duration_ms", x.duration_ms},
                 {"feedback", x.feedback}});
  return {{"primary_feedback", c.primary_feedback},
          {"primary_miss_deg", c.primary_miss_deg},
          {"final_miss_deg", c.final_miss_deg},
          {"corrections", k}};
}

void print_closed_loop(const ClosedLoopRun& c) {
  std::printf("primary saccade%s: %.3f deg off the goal\n", c.primary_feedback ? " (with feedback)" : "",
              c.primary_miss_deg);
  for (const Correction& x : c.corrections)
    std::printf("corrective saccade %d%s: %.3f deg, %d ms, then %.3f deg off\n", x.n,
                x.feedback ? " (with feedback)" : "", x.amplitude_deg, x.duration_ms, x.miss_after_deg);
}

// DIR/corrections.csv (one row per corrective saccade, linked to its primary's index in saccades.csv) and
// DIR/closed_loop.json: how many primaries and corrections, and the end-point misses before and after them.
void write_closed_loop(const std::string& dir, const std::map<std::size_t, ClosedLoopRun>& closed,
                       const ExecuteCmd& o) {
  std::string csv =
      "primary,n,aim_az_deg,aim_el_deg,miss_before_deg,miss_after_deg,amplitude_deg,duration_ms,"
      "peak_velocity_deg_s,feedback\n";
  std::vector<double> primary, final;
  std::size_t corrective = 0, with_feedback = 0;
  for (const auto& [i, c] : closed) {
    primary.push_back(c.primary_miss_deg);
    final.push_back(c.final_miss_deg);
    with_feedback += c.primary_feedback;
    for (const Correction& x : c.corrections) {
      char row[256];
      std::snprintf(row, sizeof row, "%zu,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%d,%.1f,%d\n", i, x.n, azimuth_deg(x.aim),
                    elevation_deg(x.aim), x.miss_before_deg, x.miss_after_deg, x.amplitude_deg, x.duration_ms,
                    x.peak_velocity_deg_s, x.feedback ? 1 : 0);
      csv += row;
      ++corrective;
      with_feedback += x.feedback;
    }
  }
  write_file_atomically(dir + "/corrections.csv", csv);
  auto p50_max = [](std::vector<double> v) {
    if (v.empty()) return nlohmann::json{{"p50", nullptr}, {"max", nullptr}};
    std::sort(v.begin(), v.end());
    return nlohmann::json{{"p50", v[v.size() / 2]}, {"max", v.back()}};
  };
  const nlohmann::json j = {{"feedback", o.feedback},
                            {"corrections_allowed", o.corrections},
                            {"correction_threshold_deg", o.correction_threshold_deg},
                            {"primary_saccades", closed.size()},
                            {"corrective_saccades", corrective},
                            {"saccades_with_feedback", with_feedback},
                            {"primary_miss_deg", p50_max(primary)},
                            {"final_miss_deg", p50_max(final)}};
  write_file_atomically(dir + "/closed_loop.json", j.dump(2) + "\n");
  std::printf(
      "%zu primary and %zu corrective saccades (%zu with feedback); end off the goal: primaries p50 %.3f max "
      "%.3f deg, after the corrections p50 %.3f max %.3f deg\n",
      closed.size(), corrective, with_feedback, j["primary_miss_deg"]["p50"].get<double>(),
      j["primary_miss_deg"]["max"].get<double>(), j["final_miss_deg"]["p50"].get<double>(),
      j["final_miss_deg"]["max"].get<double>());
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
  bridge::RobotStream robot(o.dds.domain, o.dds.dds_config);  // shares the client's DDS domain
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
    const auto fb = o.feedback ? bridge::plan_feedback(planned) : std::vector<wire::MotorTrajectory::Feedback>{};
    return bridge::run_on_robot(robot, req, planned.plan, settle_ms,
                                o.stream ? bridge::Delivery::Stream : bridge::Delivery::Trajectory, fb);
  };
  // the server's plan, joined with the robot's run of it (what is analysed from here on), then the corrections
  auto execute_one = [&](const PlanRequest& req, nlohmann::json* out) {
    ClosedLoopRun c;
    const Saccade planned = plan_one(req);
    if (!planned.ok()) {
      c.primary = planned;
      return c;
    }
    bridge::RobotRun run = play(req, planned, o.settle_ms);
    if (out) *out = report(req, planned, run);
    c.primary_feedback = run.status.feedback_state == wire::FeedbackState::On;
    c.primary = join(planned.plan, std::move(run.execution));
    const Vec3 goal = c.primary.plan.goal;  // a 2D goal's at the torsion the primary chose
    Vec3 end = goal, landed = landed_at(c.primary.execution);
    c.primary_miss_deg = c.final_miss_deg = rotation_between_deg(landed, goal);
    for (int n = 1; n <= o.corrections && c.final_miss_deg > o.correction_threshold_deg; ++n) {
      Correction k;
      k.n = n;
      k.start = end;
      k.aim = corrected_aim(end, landed, goal);
      k.miss_before_deg = c.final_miss_deg;
      PlanRequest r = req;
      r.start = k.start;
      r.goal = k.aim;
      r.goal_kind = GoalKind::Orientation;
      const Saccade p = plan_one(r);
      if (!p.ok()) {
        spdlog::warn("corrective saccade {} not planned: {}", n, p.message);
        break;
      }
      bridge::RobotRun kr = play(r, p, 50);  // the eye is at rest where the last one left it
      const Vec3 before = landed;
      landed = landed_at(kr.execution);
      end = p.plan.goal;
      k.feedback = kr.status.feedback_state == wire::FeedbackState::On;
      k.miss_after_deg = c.final_miss_deg = rotation_between_deg(landed, goal);
      k.amplitude_deg = rotation_between_deg(before, landed);
      k.peak_velocity_deg_s = kr.execution.metrics.peak_velocity_deg_s;
      k.duration_ms = p.plan.duration_ms;
      c.corrections.push_back(k);
    }
    return c;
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
    std::map<std::size_t, ClosedLoopRun> closed;  // what closed the loop on each primary (its Saccade aside)
    service.one = [&](std::size_t i, const PlanRequest& r) {
      ClosedLoopRun c = execute_one(r, nullptr);
      Saccade primary = std::move(c.primary);
      if (primary.ok()) closed[i] = std::move(c);
      return primary;
    };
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
    setup.provenance["robot"] = st.robot;
    setup.measured_filter = {o.filter_window, o.filter_order};
    const nlohmann::json summary = run_experiment(
        setup, &service, {}, [&](std::size_t i, const std::string& name, const Saccade* r, const std::string&) {
          if (r)
            spdlog::info("[{}] {}: {}, error {:.3f} deg on the robot", i + 1, name, to_string(r->status),
                         r->execution.metrics.final_error_deg);
        });
    print_comparison(summary);
    write_closed_loop(setup.out, closed, o);
    std::printf("\n%d of %d saccades executed on the robot; results in %s\n", summary["saccades"].get<int>(),
                summary["planned"].get<int>(), setup.out.c_str());
    return;
  }
  const PlanRequest req = plan_request_from(o.goal_deg, o.from_deg, plan_base(o.plan), plant.ranges);
  nlohmann::json j;
  const ClosedLoopRun c = execute_one(req, &j);
  const Saccade& res = c.primary;
  if (!res.ok()) throw std::runtime_error(std::string(to_string(res.status)) + ": " + res.message);
  j["closed_loop"] = closed_loop_json(c);
  if (!o.out.empty()) {
    write_trajectory_csv(o.out, res.execution.trajectory, 0.0, false, res.driving_commands());
    write_provenance_beside(o.out, provenance(plant, o.planner, "", 0, req));
  }
  if (o.json)
    std::printf("%s\n", j.dump().c_str());
  else
    print_report(j);
  if (!o.json && (o.feedback || o.corrections > 0)) print_closed_loop(c);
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
