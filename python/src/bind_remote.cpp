// eyeplant.remote: the DDS client (client/remote) for plans, step sessions and batches on running servers.
#include <pybind11/stl.h>

#include <memory>

#include "bindings.hpp"
#include "convert.hpp"
#include "experiments/experiment_run.hpp"
#include "plant/plant_config.hpp"
#include "remote/remote_client.hpp"
#include "remote/remote_saccades.hpp"
#include "saccade.hpp"
#include "wire/dds_config.hpp"
#include "wire/status.hpp"

namespace eyeplant::py {

namespace {
// The configuration a request carries: empty (each server's own plant) for None.
std::string plant_json(const pyb::object& plant) { return plant.is_none() ? std::string() : plant_params_to_json(plant_from(plant)).dump(); }

std::unique_ptr<client::RemoteClient> connect(int domain, const pyb::object& dds_config, double discovery_timeout_s, std::size_t servers) {
  if (domain < 0 || domain > 230) throw std::invalid_argument("domain must be a DDS domain id, 0 to 230");
  if (!(discovery_timeout_s > 0.0)) throw std::invalid_argument("discovery_timeout_s must be positive");
  client::RemoteOptions o;
  o.domain = static_cast<dds_domainid_t>(domain);
  o.dds_config = dds_config.is_none() ? wire::default_dds_config() : dds_config.cast<std::string>();
  o.discovery_timeout = std::chrono::milliseconds(static_cast<long>(discovery_timeout_s * 1000));
  pyb::gil_scoped_release free;
  auto c = std::make_unique<client::RemoteClient>(o);
  c->wait_for_servers(servers);
  return c;
}
}  // namespace

void bind_remote(pyb::module_& m) {
  using client::RemoteClient;
  pyb::class_<RemoteClient>(m, "Client", "A client of the eyeplant servers of one DDS domain (it waits for `servers` of them)")
      .def(pyb::init(&connect), pyb::arg("domain") = 0, pyb::arg("dds_config") = pyb::none(), pyb::arg("discovery_timeout_s") = 30.0,
           pyb::arg("servers") = 1)
      .def("servers", &RemoteClient::live_servers, "the servers answering now")
      .def(
          "plan",
          [](RemoteClient& c, const pyb::handle& goal_deg, const pyb::handle& from_deg, const std::string& planner, const pyb::handle& weights,
             const pyb::handle& beta, const pyb::handle& window, const pyb::handle& durations, int hold_ms, const std::string& goal,
             const pyb::object& plant) {
            const PlantParams params = plant_from(plant);
            const PlanRequest req = plan_request(goal_deg, from_deg, weights, beta, window, durations, hold_ms, goal, params.ranges);
            const std::string config = plant_json(plant);
            client::RemotePlan answer;
            {
              pyb::gil_scoped_release free;
              c.plan_all({req}, planner, 1, [&](const client::RemotePlan& p) { answer = p; }, {}, config);
            }
            pyb::dict d = saccade_to_python(req, answer.saccade, planner);
            d["server"] = answer.server_id;
            return d;
          },
          pyb::arg("goal_deg"), pyb::arg("from_deg") = std::vector<double>{0, 0}, pyb::arg("planner") = default_planner_name(), pyb::arg("weights") = pyb::none(),
          pyb::arg("beta") = pyb::none(), pyb::arg("window") = pyb::none(), pyb::arg("durations") = pyb::none(), pyb::arg("hold_ms") = 150,
          pyb::arg("goal") = "3d", pyb::arg("plant") = pyb::none(), "eyeplant.plan, answered by a server (plant: a configuration the request carries)")
      .def(
          "step",
          [](RemoteClient& c, const pyb::handle& commands, const pyb::handle& initial_rvec, bool surrogate, std::uint64_t session,
             const pyb::object& server, const pyb::object& plant) {
            const std::vector<Vec6> u = commands_from(commands);
            const Vec3 r0 = vec3_from(initial_rvec, "initial_rvec");
            const std::string config = plant_json(plant);
            std::string id = server.is_none() ? std::string() : server.cast<std::string>();
            wire::StepAnswer a;
            {
              pyb::gil_scoped_release free;
              if (id.empty()) id = c.live_servers().at(0);
              a = c.step(id, session, surrogate, r0, u, config);
            }
            Trajectory t;
            t.samples = a.states;
            pyb::dict d;
            d["status"] = std::string(wire::to_string(a.status));
            d["message"] = a.message;
            d["server"] = id;
            d["session"] = a.session;
            d["states"] = trajectory_to_python(t);
            return d;
          },
          pyb::arg("commands"), pyb::arg("initial_rvec") = std::vector<double>{0, 0, 0}, pyb::arg("surrogate") = false, pyb::arg("session") = 0,
          pyb::arg("server") = pyb::none(), pyb::arg("plant") = pyb::none(),
          "Step a session (0: a new one, from rest at initial_rvec) by one command per sample (1 ms; 3 ms on the surrogate);\n"
          "returns its status, session id and states (the state before the first command, then after each).")
      .def(
          "batch",
          [](RemoteClient& c, const std::string& name, const std::string& out, const std::string& planner, unsigned seed, int in_flight,
             const pyb::object& plant, const pyb::handle& weights, const pyb::handle& beta, const pyb::handle& window, const std::string& goal) {
            ExperimentSetup s = experiment_setup(name, out, planner, seed, plant, weights, beta, window, goal);
            s.provenance["servers"] = c.live_servers();
            const std::string config = plant_json(plant);
            nlohmann::json summary;
            {
              pyb::gil_scoped_release free;
              client::RemoteSaccades saccades(c, planner, in_flight, config);
              summary = run_experiment(s, &saccades, client::remote_physics(c, config));
            }
            return to_python(summary);
          },
          pyb::arg("experiment"), pyb::arg("out"), pyb::arg("planner") = default_planner_name(), pyb::arg("seed") = 1, pyb::arg("in_flight") = 16,
          pyb::arg("plant") = pyb::none(), pyb::arg("weights") = pyb::none(), pyb::arg("beta") = pyb::none(), pyb::arg("window") = pyb::none(),
          pyb::arg("goal") = "3d", "eyeplant.experiment through the servers (`eyeplant batch --experiment`), resumable in out");
}

}  // namespace eyeplant::py
