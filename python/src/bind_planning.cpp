// Planning: the planner set of a plant (linear QP, 000 eqs. 20-27; NARX, 000 eqs. 17-19 and 002 eq. S11), the
// surrogate (load, free run, evaluate, train) and the experiments of `eyeplant experiment`.
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <memory>
#include <thread>

#include "bindings.hpp"
#include "convert.hpp"
#include "eyeplant/experiments/experiment_run.hpp"
#include "eyeplant/planners/planner_set.hpp"
#include "eyeplant/plant/plant_config.hpp"
#include "eyeplant/surrogate/default_surrogate.hpp"
#include "eyeplant/surrogate/evaluation.hpp"
#include "eyeplant/surrogate/narx_file.hpp"
#include "eyeplant/surrogate/training_data.hpp"
#include "saccade.hpp"

namespace eyeplant::py {

namespace {
// A progress callback of Python, called with the GIL held; None: nothing.
SurrogateFraction fraction_callback(const pyb::object& progress) {
  if (progress.is_none()) return {};
  return [progress](double f) {
    pyb::gil_scoped_acquire hold;
    progress(f);
  };
}

pyb::dict plan_with(PlannerSet& set, const std::string& planner, const pyb::handle& goal_deg,
                    const pyb::handle& from_deg, const pyb::handle& weights, const pyb::handle& beta,
                    const pyb::handle& window, const pyb::handle& durations, int hold_ms, const std::string& goal,
                    bool feedback_gains) {
  PlanRequest req =
      plan_request(goal_deg, from_deg, weights, beta, window, durations, hold_ms, goal, set.model().params().ranges);
  req.feedback_gains = feedback_gains;
  if (const std::string why = validate_request(set.model(), req); !why.empty())
    throw std::invalid_argument("invalid_request: " + why);
  Saccade s;
  {
    pyb::gil_scoped_release free;
    s = plan_and_execute(set, planner, req);
  }
  return saccade_to_python(req, s, planner);
}

#define EYEPLANT_PLAN_ARGS                                                                                       \
  pyb::arg("goal_deg"), pyb::arg("from_deg") = std::vector<double>{0, 0},                                        \
                        pyb::arg("planner") = default_planner_name(), pyb::arg("weights") = pyb::none(),         \
                        pyb::arg("beta") = pyb::none(), pyb::arg("window") = pyb::none(),                        \
                        pyb::arg("durations") = pyb::none(), pyb::arg("hold_ms") = 150, pyb::arg("goal") = "3d", \
                        pyb::arg("feedback_gains") = false

const char* kPlanDoc =
    "Plan a saccade from from_deg to goal_deg ((azimuth, elevation), deg) and execute it on the physics.\n"
    "planner: 'linear', 'narx' or 'physics' (default 'narx', as on the command line); weights: {term: weight} of the "
    "cost table (`eyeplant costs`); beta (1/ms) and window\n"
    "(samples) of 000 eqs. 20-21; durations: candidate D in ms; goal: '3d' (the orientation, zero torsion) or '2d' "
    "(the line of\n"
    "sight alone: the costs, the fixation cost among them, choose the end torsion); feedback_gains: also the LQR gains "
    "along the\nplanned run (feedback_gains: N lists of the 36 entries of K, row-major). Returns the plan (status, "
    "duration_ms, costs, sweep,\n"
    "final_error_deg, ...) with commands (N, 6) and trajectory (arrays).";
}  // namespace

void bind_planning(pyb::module_& m) {
  pyb::class_<PlannerSet>(m, "Planners",
                          "Every planner of one plant, kept for many plans (the linearizations are made once)")
      .def(pyb::init([](const pyb::object& plant, const pyb::object& surrogate, const std::string& recipe) {
             const PlantParams params = plant_from(plant);
             const std::string path = surrogate.is_none() ? std::string() : surrogate.cast<std::string>();
             const SurrogateRecipe r = SurrogateRecipe::named(recipe);
             pyb::gil_scoped_release free;
             return std::make_unique<PlannerSet>(params, path, SurrogateLog{}, ShootingOptions{}, r);
           }),
           pyb::arg("plant") = pyb::none(), pyb::arg("surrogate") = pyb::none(), pyb::arg("recipe") = "default",
           "surrogate: a model file for narx, or None for the plant's cached one of `recipe` (trained on first use)")
      .def("plan", &plan_with, pyb::arg("planner") = default_planner_name(), pyb::arg("goal_deg"),
           pyb::arg("from_deg") = std::vector<double>{0, 0}, pyb::arg("weights") = pyb::none(),
           pyb::arg("beta") = pyb::none(), pyb::arg("window") = pyb::none(), pyb::arg("durations") = pyb::none(),
           pyb::arg("hold_ms") = 150, pyb::arg("goal") = "3d", pyb::arg("feedback_gains") = false, kPlanDoc)
      .def_property_readonly_static("names", [](const pyb::object&) {
        std::vector<std::string> names;
        for (const PlannerTraits& p : kPlanners) names.emplace_back(p.name);
        return names;
      });

  m.def(
      "plan",
      [](const pyb::handle& goal_deg, const pyb::handle& from_deg, const std::string& planner,
         const pyb::handle& weights, const pyb::handle& beta, const pyb::handle& window, const pyb::handle& durations,
         int hold_ms, const std::string& goal, bool feedback_gains, const pyb::object& plant,
         const pyb::object& surrogate) {
        const PlantParams params = plant_from(plant);
        const std::string path = surrogate.is_none() ? std::string() : surrogate.cast<std::string>();
        PlannerSet set(params, path);
        return plan_with(set, planner, goal_deg, from_deg, weights, beta, window, durations, hold_ms, goal,
                         feedback_gains);
      },
      EYEPLANT_PLAN_ARGS, pyb::arg("plant") = pyb::none(), pyb::arg("surrogate") = pyb::none(), kPlanDoc);

  pyb::class_<NarxModel>(m, "Surrogate", "The NARX surrogate (002 eq. S11): x = [r, omega], a step of 3 ms")
      .def_static(
          "load",
          [](const std::string& path, const pyb::object& plant) {
            return load_narx(path, plant_hash(plant_from(plant)));
          },
          pyb::arg("path"), pyb::arg("plant") = pyb::none(),
          "a model file, refused when it was trained on another plant")
      .def_property_readonly("hash", [](const NarxModel& n) { return surrogate_hash(n); })
      .def(
          "predict",
          [](const NarxModel& n, const pyb::handle& x0, const pyb::handle& x1, const pyb::handle& x2,
             const pyb::handle& u) {
            const auto six = [](const pyb::handle& a, const char* what) {
              const std::vector<Vec6> v =
                  commands_from(pyb::module_::import("numpy").attr("reshape")(a, pyb::make_tuple(1, 6)), what);
              return v.front();
            };
            return rows_to_numpy<6>({n.predict(six(x0, "x0"), six(x1, "x1"), six(x2, "x2"), six(u, "u"))})
                .attr("reshape")(6);
          },
          pyb::arg("x0"), pyb::arg("x1"), pyb::arg("x2"), pyb::arg("u"),
          "x_{k+1} from x_k, x_{k-1}, x_{k-2} and the command held over the step")
      .def(
          "free_run",
          [](const NarxModel& n, const pyb::handle& x0, const pyb::handle& commands) {
            const Vec6 start =
                commands_from(pyb::module_::import("numpy").attr("reshape")(x0, pyb::make_tuple(1, 6)), "x0").front();
            const std::vector<Vec6> u = commands_in_range(commands, default_plant_params().ranges);
            std::vector<Vec6> x = {start, start, start};  // at rest before the first step
            for (const Vec6& uk : u) x.push_back(n.predict(x[x.size() - 1], x[x.size() - 2], x[x.size() - 3], uk));
            x.erase(x.begin(), x.begin() + 2);
            return rows_to_numpy<6>(x);
          },
          pyb::arg("x0"), pyb::arg("commands"),
          "the states (N + 1, 6) from rest at x0, one command (6,) per 3 ms step, on its own predictions")
      .def(
          "evaluate",
          [](const NarxModel& n, const pyb::object& plant, const std::string& recipe) {
            const PlantModel model(plant_from(plant));
            const SurrogateRecipe r = SurrogateRecipe::named(recipe);
            NarxEvaluation e;
            {
              pyb::gil_scoped_release free;
              e = evaluate_narx(n, generate_training_data(model, r.test));
            }
            return to_python(evaluation_to_json(e));
          },
          pyb::arg("plant") = pyb::none(), pyb::arg("recipe") = "quick",
          "one-step and free-run errors on held-out data of the recipe");

  m.def(
      "train_surrogate",
      [](const std::string& path, const pyb::object& plant, const std::string& recipe, const pyb::object& progress) {
        const PlantModel model(plant_from(plant));
        const SurrogateRecipe r = SurrogateRecipe::named(recipe);
        const SurrogateFraction fraction = fraction_callback(progress);
        TrainedSurrogate t;
        {
          pyb::gil_scoped_release free;
          t = train_surrogate(model, r, path, {}, fraction);
        }
        pyb::dict d;
        d["path"] = path;
        d["hash"] = surrogate_hash(t.model);
        d["seconds"] = t.report.seconds;
        d["samples"] = t.report.samples;
        d["evaluation"] = to_python(evaluation_to_json(t.evaluation));
        return d;
      },
      pyb::arg("path"), pyb::arg("plant") = pyb::none(), pyb::arg("recipe") = "quick",
      pyb::arg("progress") = pyb::none(),
      "Generate data on the physics, train a surrogate of `recipe` ('quick': seconds; 'default': minutes) and write it "
      "to path;\n"
      "progress(fraction) is called as it goes.");

  m.def(
      "experiment",
      [](const std::string& name, const std::string& out, const std::string& planner, unsigned seed,
         const pyb::object& plant, const pyb::object& surrogate, const pyb::handle& weights, const pyb::handle& beta,
         const pyb::handle& window, int threads, const std::string& goal, bool restart) {
        ExperimentSetup s = experiment_setup(name, out, planner, seed, plant, weights, beta, window, goal);
        s.restart = restart;
        const std::string path = surrogate.is_none() ? std::string() : surrogate.cast<std::string>();
        nlohmann::json summary;
        {
          pyb::gil_scoped_release free;
          if (!plans_saccades(name)) {
            const PlantModel model(s.plant);
            summary = reported(s, run_experiment(s, nullptr, local_physics(model)));
          } else {
            PlannerSet set(s.plant, path);
            const Planner& p = set.planner(planner);
            if (needs_surrogate(planner)) s.provenance.surrogate_hash = surrogate_hash(set.surrogate());
            LocalSaccades saccades(p, set.model(), threads);
            summary = reported(s, run_experiment(s, &saccades, local_physics(set.model())));
          }
        }
        return to_python(summary);
      },
      pyb::arg("name"), pyb::arg("out"), pyb::arg("planner") = default_planner_name(), pyb::arg("seed") = 1,
      pyb::arg("plant") = pyb::none(), pyb::arg("surrogate") = pyb::none(), pyb::arg("weights") = pyb::none(),
      pyb::arg("beta") = pyb::none(), pyb::arg("window") = pyb::none(),
      pyb::arg("threads") = static_cast<int>(std::max(1u, std::thread::hardware_concurrency())),
      pyb::arg("goal") = "3d", pyb::arg("restart") = false,
      "Run an experiment of `eyeplant experiment` (experiment_names()) into out and return its summary "
      "(summary.json). A folder of the same options resumes; one made with other options raises ValueError naming "
      "them, unless restart=True, which removes its results first.");
  m.def("experiment_names", [] { return experiment_names(); });
}

}  // namespace eyeplant::py
