// eyeplant.remote: the DDS client (client/remote) for plans, step sessions and batches on running servers.
#include <dlfcn.h>
#include <pybind11/stl.h>

#include <cstdlib>
#include <filesystem>
#include <memory>

#include "bindings.hpp"
#include "convert.hpp"
#include "eyeplant/experiments/experiment_run.hpp"
#include "eyeplant/plant/plant_config.hpp"
#include "eyeplant/remote/remote_client.hpp"
#include "eyeplant/remote/remote_saccades.hpp"
#include "eyeplant/wire/service/status.hpp"
#include "saccade.hpp"

namespace eyeplant::py {

namespace {
// The shipped loopback configuration, found from where this module's shared object lies (a Python process's
// executable is the interpreter, so data_dir.hpp's search beside it finds nothing): build/python/eyeplant ->
// build/share/eyeplant, <prefix>/lib/python3/dist-packages/eyeplant -> <prefix>/share/eyeplant (the .deb's /usr too).
std::vector<std::filesystem::path> shipped_dds_configs() {
  static const char anchor = 0;  // any address inside this shared object
  Dl_info info{};
  if (dladdr(&anchor, &info) == 0 || info.dli_fname == nullptr) return {};
  std::error_code ec;
  const std::filesystem::path here = std::filesystem::weakly_canonical(info.dli_fname, ec).parent_path();
  return {(here / EYEPLANT_PY_TO_BUILD_DATA / "dds" / "loopback.xml").lexically_normal(),
          (here / EYEPLANT_PY_TO_INSTALLED_DATA / "dds" / "loopback.xml").lexically_normal()};
}

// $EYEPLANT_DDS_CONFIG, else the first shipped configuration that exists; never Cyclone's defaults, which find no
// server on a loopback without multicast: a sentence naming where it looked instead.
std::string default_dds_config() {
  if (const char* env = std::getenv("EYEPLANT_DDS_CONFIG"); env && *env) return env;
  std::string looked;
  for (const std::filesystem::path& p : shipped_dds_configs()) {
    std::error_code ec;
    if (std::filesystem::exists(p, ec)) return p.string();
    // appended piecewise: GCC 12's LTO warns (-Wstringop-overflow, a false positive) on "literal" + std::string here
    if (!looked.empty()) looked += ", ";
    looked += p.string();
  }
  std::string why =
      "no DDS configuration: $EYEPLANT_DDS_CONFIG is not set and none lies beside the module (looked for ";
  why += looked;
  why += "); pass dds_config=FILE (the server's --dds-config)";
  throw std::runtime_error(why);
}

// The configuration a request carries: empty (each server's own plant) for None.
std::string plant_json(const pyb::object& plant) {
  return plant.is_none() ? std::string() : plant_params_to_json(plant_from(plant)).dump();
}

std::unique_ptr<client::RemoteClient> connect(int domain, const pyb::object& dds_config, double discovery_timeout_s,
                                              std::size_t servers) {
  if (domain < 0 || domain > 230) throw std::invalid_argument("domain must be a DDS domain id, 0 to 230");
  if (!(discovery_timeout_s > 0.0)) throw std::invalid_argument("discovery_timeout_s must be positive");
  client::RemoteOptions o;
  o.domain = static_cast<dds_domainid_t>(domain);
  o.dds_config = dds_config.is_none() ? default_dds_config() : dds_config.cast<std::string>();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(o.dds_config, ec))
    throw std::invalid_argument("dds_config '" + o.dds_config + "' is not a file");
  o.discovery_timeout = std::chrono::milliseconds(static_cast<long>(discovery_timeout_s * 1000));
  pyb::module_::import("logging")
      .attr("getLogger")("eyeplant")
      .attr("info")("eyeplant.remote: domain " + std::to_string(domain) + ", DDS configuration " + o.dds_config);
  pyb::gil_scoped_release free;
  auto c = std::make_unique<client::RemoteClient>(o);
  c->wait_for_servers(servers);
  return c;
}
}  // namespace

void bind_remote(pyb::module_& m) {
  using client::RemoteClient;
  m.attr("DEFAULT_DOMAIN") = static_cast<int>(wire::kDefaultDomain);  // the server's and the CLI's --domain default
  m.def(
      "default_dds_config", [] { return default_dds_config(); },
      "The DDS configuration a Client uses when none is given: $EYEPLANT_DDS_CONFIG, else the loopback.xml shipped "
      "beside this\n"
      "module (build/share/eyeplant/dds, or <prefix>/share/eyeplant/dds when installed); raises RuntimeError when "
      "there is none.");
  pyb::class_<RemoteClient>(
      m, "Client",
      "A client of the eyeplant servers of one DDS domain (it waits for `servers` of them); domain and dds_config\n"
      "default to the server's (DEFAULT_DOMAIN, default_dds_config()), and the attributes say which it uses.")
      .def(pyb::init(&connect), pyb::arg("domain") = static_cast<int>(wire::kDefaultDomain),
           pyb::arg("dds_config") = pyb::none(), pyb::arg("discovery_timeout_s") = 30.0, pyb::arg("servers") = 1)
      .def_property_readonly("domain", [](const RemoteClient& c) { return static_cast<int>(c.options().domain); })
      .def_property_readonly("dds_config", [](const RemoteClient& c) { return c.options().dds_config; })
      .def("servers", &RemoteClient::live_servers, "the servers answering now")
      .def(
          "plan",
          [](RemoteClient& c, const pyb::handle& goal_deg, const pyb::handle& from_deg, const std::string& planner,
             const pyb::handle& weights, const pyb::handle& beta, const pyb::handle& window,
             const pyb::handle& durations, int hold_ms, const std::string& goal, const pyb::object& plant,
             bool feedback_gains) {
            const PlantParams params = plant_from(plant);
            PlanRequest req =
                plan_request(goal_deg, from_deg, weights, beta, window, durations, hold_ms, goal, params.ranges);
            req.feedback_gains = feedback_gains;
            const std::string config = plant_json(plant);
            client::RemotePlan answer;
            {
              pyb::gil_scoped_release free;
              c.plan_all(
                  {req}, planner, 1, [&](const client::RemotePlan& p) { answer = p; }, {}, config);
            }
            pyb::dict d = saccade_to_python(req, answer.saccade, planner);
            d["server"] = answer.server_id;
            return d;
          },
          pyb::arg("goal_deg"), pyb::arg("from_deg") = std::vector<double>{0, 0},
          pyb::arg("planner") = default_planner_name(), pyb::arg("weights") = pyb::none(),
          pyb::arg("beta") = pyb::none(), pyb::arg("window") = pyb::none(), pyb::arg("durations") = pyb::none(),
          pyb::arg("hold_ms") = 150, pyb::arg("goal") = "3d", pyb::arg("plant") = pyb::none(),
          pyb::arg("feedback_gains") = false,
          "eyeplant.plan, answered by a server (plant: a configuration the request carries)")
      .def(
          "step",
          [](RemoteClient& c, const pyb::handle& commands, const pyb::handle& initial_rvec, bool surrogate,
             std::uint64_t session, const pyb::object& server, const pyb::object& plant, const pyb::object& feedback) {
            const RangeParams ranges = plant_from(plant).ranges;  // the server checks them too, against its own plant
            const std::vector<Vec6> u = commands_in_range(commands, ranges);
            const std::vector<TrackingPoint> fb =
                feedback.is_none() ? std::vector<TrackingPoint>{} : tracking_points_from(feedback);
            const Vec3 r0 = rvec_in_range(initial_rvec, ranges, "initial_rvec");
            const std::string config = plant_json(plant);
            std::string id = server.is_none() ? std::string() : server.cast<std::string>();
            wire::StepAnswer a;
            {
              pyb::gil_scoped_release free;
              if (id.empty()) id = c.live_servers().at(0);
              a = c.step(id, session, surrogate, r0, u, config, fb);
            }
            // a request the server refuses is bad input, as everywhere in the module; a run that leaves the range
            // (out_of_range) is an answer, with the samples before it
            if (a.status == wire::ReplyStatus::InvalidRequest) throw std::invalid_argument(a.message);
            Trajectory t;
            t.samples = a.states;
            pyb::dict d;
            d["status"] = std::string(wire::to_string(a.status));
            d["message"] = a.message;
            d["server"] = id;
            d["session"] = a.session;
            d["states"] = trajectory_to_python(t);
            d["feedback_steps"] = a.feedback_steps;
            d["feedback_clips"] = a.feedback_clips;
            return d;
          },
          pyb::arg("commands"), pyb::arg("initial_rvec") = std::vector<double>{0, 0, 0}, pyb::arg("surrogate") = false,
          pyb::arg("session") = 0, pyb::arg("server") = pyb::none(), pyb::arg("plant") = pyb::none(),
          pyb::arg("feedback") = pyb::none(),
          "Step a session (0: a new one, from rest at initial_rvec) by one command per sample (1 ms; 3 ms on the "
          "surrogate);\n"
          "returns its status, session id and states (the state before the first command, then after each).\n"
          "feedback: a plan answered with feedback_gains=True whose commands these are; the server corrects each on "
          "the\nsession's state, u = command - K dx (physics only; feedback_steps and feedback_clips say how many).")
      .def(
          "batch",
          [](RemoteClient& c, const std::string& name, const std::string& out, const std::string& planner,
             unsigned seed, int in_flight, const pyb::object& plant, const pyb::handle& weights,
             const pyb::handle& beta, const pyb::handle& window, const std::string& goal, bool restart) {
            ExperimentSetup s = experiment_setup(name, out, planner, seed, plant, weights, beta, window, goal);
            s.restart = restart;
            s.provenance.servers = c.live_servers();
            const std::string config = plant_json(plant);
            nlohmann::json summary;
            {
              pyb::gil_scoped_release free;
              client::RemoteSaccades saccades(c, planner, in_flight, config);
              summary = reported(s, run_experiment(s, &saccades, client::remote_physics(c, config)));
            }
            return to_python(summary);
          },
          pyb::arg("experiment"), pyb::arg("out"), pyb::arg("planner") = default_planner_name(), pyb::arg("seed") = 1,
          pyb::arg("in_flight") = 16, pyb::arg("plant") = pyb::none(), pyb::arg("weights") = pyb::none(),
          pyb::arg("beta") = pyb::none(), pyb::arg("window") = pyb::none(), pyb::arg("goal") = "3d",
          pyb::arg("restart") = false,
          "eyeplant.experiment through the servers (`eyeplant batch --experiment`), resumable in out (restart=True "
          "starts over; a folder of other options raises ValueError otherwise)");
}

}  // namespace eyeplant::py
