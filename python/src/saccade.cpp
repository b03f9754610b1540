#include "saccade.hpp"

#include "eyeplant/io/experiment_json.hpp"
#include "eyeplant/io/plan_json.hpp"
#include "eyeplant/io/provenance.hpp"

namespace eyeplant::py {

pyb::dict saccade_to_python(const PlanRequest& req, const Saccade& s, const std::string& planner) {
  pyb::dict d = to_python(saccade_to_json(req, s, planner));
  d["commands"] = rows_to_numpy<6>(s.driving_commands());
  d["trajectory"] = trajectory_to_python(s.execution.trajectory);
  return d;
}

ExperimentSetup experiment_setup(const std::string& name, const std::string& out, const std::string& planner,
                                 unsigned seed, const pyb::object& plant, const pyb::handle& weights,
                                 const pyb::handle& beta, const pyb::handle& window, const std::string& goal) {
  check_experiment_name(name);
  ExperimentSetup s;
  s.name = name;
  s.seed = seed;
  s.out = out;
  s.plant = plant_from(plant);
  s.base = plan_request(pyb::make_tuple(0, 0), pyb::make_tuple(0, 0), weights, beta, window, pyb::none(), 150, goal,
                        s.plant.ranges);
  s.provenance = provenance(s.plant, planner, "", seed, s.base);
  s.provenance.from = "python";
  return s;
}

nlohmann::json reported(const ExperimentSetup& setup, const ExperimentResult& result) {
  write_experiment_report(setup.out, result);
  return experiment_summary_json(result, result.provenance);
}

}  // namespace eyeplant::py
