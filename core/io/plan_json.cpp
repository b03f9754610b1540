#include "io/plan_json.hpp"

namespace eyeplant {

namespace {
nlohmann::json costs_json(const Costs& c) {
  return {{"duration", c.duration}, {"accuracy", c.accuracy}, {"energy", c.energy},
          {"equilibrium", c.equilibrium}, {"last_input", c.last_input}, {"total", c.total}};
}
nlohmann::json vec(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }
}  // namespace

nlohmann::json plan_to_json(const PlanRequest& req, const PlanResult& r, const std::string& planner) {
  nlohmann::json j;
  j["planner"] = planner;
  j["status"] = to_string(r.status);
  if (!r.message.empty()) j["message"] = r.message;
  j["start_rvec"] = vec(req.start);
  j["goal_rvec"] = vec(req.goal);
  j["start_deg"] = {azimuth_deg(req.start), elevation_deg(req.start)};
  j["goal_deg"] = {azimuth_deg(req.goal), elevation_deg(req.goal)};
  if (r.status == PlanStatus::InvalidRequest || r.status == PlanStatus::Unreachable) return j;
  const SaccadeMetrics& m = r.execution.metrics;
  j["duration_ms"] = r.duration_ms;
  j["final_error_deg"] = m.final_error_deg;
  j["final_rotation_error_deg"] = m.final_rotation_error_deg;
  j["peak_velocity_deg_s"] = m.peak_velocity_deg_s;
  j["slack"] = m.slack;
  j["slack_samples"] = m.slack_samples;
  j["settles"] = m.settles;
  j["drift_deg"] = m.drift_deg;
  j["prediction_error_deg"] = r.prediction_error_deg;
  j["plan_time_ms"] = r.plan_time_ms;
  if (!r.execution.trajectory.samples.empty()) {
    const Vec3 end = r.execution.trajectory.samples.back().r;
    j["end_rvec"] = vec(end);
    j["end_deg"] = {azimuth_deg(end), elevation_deg(end)};
  }
  j["costs"] = costs_json(r.costs);
  j["sweep"] = nlohmann::json::array();
  for (const DurationCost& d : r.sweep) j["sweep"].push_back({{"duration_ms", d.duration_ms}, {"costs", costs_json(d.costs)}});
  j["rest_start_u"] = vec(r.rest_start);
  j["rest_goal_u"] = vec(r.rest_goal);
  j["commands"] = nlohmann::json::array();
  for (const Vec6& u : r.commands) j["commands"].push_back(vec(u));
  return j;
}

}  // namespace eyeplant
