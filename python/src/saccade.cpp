#include "saccade.hpp"

#include "io/plan_json.hpp"

namespace eyeplant::py {

pyb::dict saccade_to_python(const PlanRequest& req, const Saccade& s, const std::string& planner) {
  pyb::dict d = to_python(saccade_to_json(req, s, planner));
  d["commands"] = rows_to_numpy<6>(s.driving_commands());
  d["trajectory"] = trajectory_to_python(s.execution.trajectory);
  return d;
}

}  // namespace eyeplant::py
