#include "eyeplant/io/plan_json.hpp"

#include <cmath>

namespace eyeplant {

namespace {
nlohmann::json vec(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }
}  // namespace

nlohmann::json costs_to_json(const Costs& c) {
  nlohmann::json j;
  for (const CostTermSpec& t : cost_terms()) j[std::string(t.name)] = c[t.term];
  j["total"] = c.total;
  return j;
}

nlohmann::json weights_to_json(const CostWeights& w) {
  nlohmann::json j;
  for (const CostTermSpec& t : cost_terms()) j[std::string(t.name)] = w[t.term];
  j["beta_per_ms"] = w.beta;
  j["window"] = w.window;
  return j;
}

nlohmann::json saccade_to_json(const PlanRequest& req, const Saccade& s, const std::string& planner) {
  const Plan& p = s.plan;
  nlohmann::json j;
  j["planner"] = planner;
  j["status"] = to_string(s.status);
  if (!s.message.empty()) j["message"] = s.message;
  j["start_rvec"] = vec(req.start);
  j["goal_rvec"] = vec(req.goal);
  j["start_deg"] = {azimuth_deg(req.start), elevation_deg(req.start)};
  j["goal_deg"] = {azimuth_deg(req.goal), elevation_deg(req.goal)};
  j["goal_kind"] = kGoalKindNames[static_cast<std::size_t>(req.goal_kind)];
  if (p.status == PlanStatus::InvalidRequest || p.status == PlanStatus::Unreachable) return j;
  const SaccadeMetrics& m = s.execution.metrics;
  j["duration_ms"] = p.duration_ms;
  j["final_error_deg"] = m.final_error_deg;
  j["final_rotation_error_deg"] = m.final_rotation_error_deg;
  j["peak_velocity_deg_s"] = m.peak_velocity_deg_s;
  j["slack"] = m.slack;
  j["slack_samples"] = m.slack_samples;
  j["settles"] = m.settles;
  j["drift_deg"] = m.drift_deg;
  j["prediction_error_deg"] = s.prediction_error_deg;
  j["plan_time_ms"] = p.plan_time_ms;
  if (!s.execution.trajectory.samples.empty()) {
    const Vec3 end = s.execution.trajectory.samples.back().r;
    j["end_rvec"] = vec(end);
    j["end_deg"] = {azimuth_deg(end), elevation_deg(end)};
  }
  j["weights"] = weights_to_json(p.weights);
  j["costs"] = costs_to_json(p.costs);
  j["sweep"] = nlohmann::json::array();
  for (const DurationCost& d : p.sweep)
    j["sweep"].push_back({{"duration_ms", d.duration_ms}, {"costs", costs_to_json(d.costs)}});
  j["planned_goal_rvec"] = vec(p.goal);  // the end held: the goal, or a 2D goal's at the torsion chosen
  j["planned_goal_torsion_deg"] = torsion_deg(p.goal);
  if (!p.torsion_sweep.empty()) {
    j["torsion_sweep"] = nlohmann::json::array();
    for (const TorsionCost& t : p.torsion_sweep)
      j["torsion_sweep"].push_back({{"torsion_deg", t.torsion_deg},
                                    {"total", std::isfinite(t.total) ? nlohmann::json(t.total) : nlohmann::json()}});
  }
  j["rest_start_u"] = vec(p.rest_start);
  j["rest_goal_u"] = vec(p.rest_goal);
  j["commands"] = nlohmann::json::array();
  for (const Vec6& u : p.commands) j["commands"].push_back(vec(u));
  if (!s.gains.empty()) {  // K_k row-major, one per command (linearize/tracking_lqr.hpp)
    j["feedback_gains"] = nlohmann::json::array();
    for (const TrackingGain& k : s.gains) {
      const Eigen::Matrix<double, 6, 6, Eigen::RowMajor> rows = k;
      j["feedback_gains"].push_back(std::vector<double>(rows.data(), rows.data() + 36));
    }
  }
  return j;
}

}  // namespace eyeplant
