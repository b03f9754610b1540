#include "saccade.hpp"

#include "common/version.hpp"
#include "io/plan_json.hpp"
#include "planners/duration_search.hpp"
#include "plant/plant_config.hpp"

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
  s.provenance = {{"version", kVersion},
                  {"isa", kIsa},
                  {"plant_hash", plant_hash(s.plant)},
                  {"plant", plant_params_to_json(s.plant)},
                  {"seed", seed},
                  {"planner", planner},
                  {"from", "python"},
                  {"durations_ms", default_durations_ms()},
                  {"goal", goal},
                  {"hold_ms", s.base.hold_ms}};
  if (const std::optional<PlannerKind> k = planner_kind(planner)) {
    s.provenance["weights"] =
        weights_to_json(s.base.weights.applied_to(default_weights(*k, s.plant.motor_noise.on(), s.base.goal_kind)));
    s.provenance["duration_search"] =
        kDurationStrategyNames[static_cast<std::size_t>(planner_traits(*k).duration_strategy)];
  }
  return s;
}

}  // namespace eyeplant::py
