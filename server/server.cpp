#include "server.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <future>
#include <optional>
#include <stdexcept>
#include <thread>

#include "atlases.hpp"
#include "dispatcher.hpp"
#include "eyeplant/common/version.hpp"
#include "eyeplant/plant/plant_config.hpp"
#include "eyeplant/surrogate/narx.hpp"
#include "eyeplant/wire/entity.hpp"
#include "eyeplant/wire/reader_writer.hpp"
#include "eyeplant/wire/topics.hpp"
#include "plan_cost.hpp"
#include "service_manager.hpp"

namespace eyeplant::server {

namespace {
std::string default_id() {
  char host[64] = {0};
  gethostname(host, sizeof host - 1);
  return std::string(host) + "-" + std::to_string(getpid());
}

wire::ServerInfo status_of(const std::string& id, const Endpoint& endpoint, const Dispatcher& dispatcher,
                           const Sessions& sessions, const Plants& plants, const std::string& plant,
                           const std::string& surrogate, int workers, bool ros2) {
  wire::ServerInfo s;
  s.id = id;
  s.version = kVersion;
  s.partition = endpoint.partition();
  s.plant_hash = plant;
  s.surrogate_hash = surrogate;
  s.capabilities = server_capabilities(ros2);
  s.workers = workers;
  s.queued = static_cast<int32_t>(dispatcher.queued() + dispatcher.waiting_for_surrogates());
  s.in_flight = dispatcher.in_flight();
  s.served = dispatcher.served();
  s.sessions = sessions.size();
  s.clients = static_cast<std::uint32_t>(endpoint.clients());
  s.plants = plants.held();
  return s;
}
// Another live server under this id, as its status on the status topic says: two of them would both answer every
// request of their partition. Looked for during `look` (on a participant of its own, while the plant loads); the
// sentence of the refusal, or empty.
std::string live_server_with(const ServerOptions& o, const std::string& id, std::chrono::milliseconds look) {
  wire::Participant participant(o.domain, o.dds_config);
  wire::Topics topics(participant.get());
  wire::Qos q;
  wire::set_status_qos(q.get(), o.lease_ms);
  const wire::Reader<wire::StatusMsg> reader(participant.get(), topics.status, q, "creating a status reader");
  bool live = false;
  for (const auto until = std::chrono::steady_clock::now() + look; !live && std::chrono::steady_clock::now() < until;) {
    reader.take_each([&](const wire::StatusMsg& m, const dds_sample_info_t& info) {
      live = live || (info.valid_data && info.instance_state == DDS_IST_ALIVE && wire::read_string(m.server_id) == id);
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (!live) return {};
  return "another server with id '" + id + "' is live in domain " + std::to_string(o.domain) +
         " (its status is on the status topic); give this one another --id, or stop that one first";
}

// Every training of the server gives up when it stops (SIGTERM) instead of running on for a minute (issue 35).
SurrogateRecipe cancelled_by(SurrogateRecipe r, const std::atomic<bool>& stop) {
  r.data.cancel = r.test.cancel = r.training.cancel = &stop;
  return r;
}
}  // namespace

std::string server_capabilities(bool ros2) {
  std::string plan;
  for (const PlannerTraits& p : kPlanners) plan += (plan.empty() ? "" : ",") + std::string(p.name);
  return "plan:" + plan + " step:physics,surrogate" + (ros2 ? " ros2" : "");
}

void run_server(const ServerOptions& o, const std::atomic<bool>& stop) {
  const std::string id = o.id.empty() ? default_id() : o.id;
  const std::optional<AtlasGrid> atlas = atlas_grid(o.atlas);  // a bad --atlas is refused before the plant loads
  // discovery on loopback takes tens of ms; the look overlaps the plant's loading
  auto duplicate =
      std::async(std::launch::async, [&] { return live_server_with(o, id, std::chrono::milliseconds(1000)); });
  ServiceManager systemd;
  systemd.status("loading (or training, about a minute) the surrogate of its plant");
  Plants plants(
      o.plant_config.empty() ? default_plant_params() : load_plant_config(o.plant_config), o.surrogate,
      static_cast<std::size_t>(o.max_plants), cancelled_by(SurrogateRecipe::named(o.surrogate_recipe), stop),
      [](const std::string& s) { spdlog::info("{}", s); }, o.workers, static_cast<std::uintmax_t>(o.cache_mb) << 20);
  const PlannerSet& own = *plants.own();
  const std::string plant = plant_hash(own.model().params());
  const std::string surrogate =
      surrogate_hash(plants.own()->surrogate());  // loaded (or trained and cached) before announcing
  if (const std::string why = duplicate.get(); !why.empty()) throw std::runtime_error(why);
  std::optional<AtlasBuilds> atlases;  // after the surrogate, in the background; cancelled and joined last
  if (atlas) atlases.emplace(plants.own(), *atlas, [](const std::string& s) { spdlog::info("{}", s); });
  Sessions sessions(std::chrono::seconds(o.session_idle_s), static_cast<std::size_t>(o.sessions_per_client));
  const auto heavy = [limit = o.heavy_plan_ms](const Job& j) {
    const auto* plan = std::get_if<PlanJob>(&j);
    return plan && estimated_plan_ms(plan->call) > limit;
  };
  Jobs queue(static_cast<std::size_t>(o.queued_per_client), std::chrono::microseconds(200), heavy,
             static_cast<std::size_t>(std::max(1, o.workers - 1)));
  Endpoint* reply_to = nullptr;  // set below: a refusal is answered from the endpoint's own threads
  Endpoint endpoint(
      {o.domain, o.dds_config, o.lease_ms, static_cast<std::size_t>(o.replies_per_client), o.ros2}, id,
      [&](PlanJob j) {
        if (const double ms = estimated_plan_ms(j.call); ms > o.max_plan_ms)
          reply_to->send(refuse_plan(j, wire::ReplyStatus::InvalidRequest, over_budget(ms, o.max_plan_ms), id),
                         j.requester);
        else
          submit(queue, *reply_to, std::move(j), id);
      },
      [&](StepJob j) { submit(queue, *reply_to, std::move(j), id); });
  reply_to = &endpoint;
  Dispatcher dispatcher(queue, plants, sessions, endpoint, id, o.workers, std::chrono::seconds(o.log_summary_s),
                        {o.trainings, static_cast<std::size_t>(o.trainings_waiting)});
  auto status = [&] {
    return status_of(id, endpoint, dispatcher, sessions, plants, plant, surrogate, o.workers, o.ros2);
  };

  endpoint.publish(status());
  spdlog::info("server {} ready in domain {} (partition {}), {} worker(s), plant {}, surrogate {}", id, o.domain,
               endpoint.partition(), o.workers, plant, surrogate);
  systemd.ready("serving in domain " + std::to_string(o.domain) + " as " + id + ", plant " + plant);
  auto last_upkeep = std::chrono::steady_clock::now();
  while (!stop) {
    endpoint.poll(systemd.wait_at_most(std::chrono::milliseconds(200)));
    systemd.keep_alive();
    if (std::chrono::steady_clock::now() - last_upkeep > std::chrono::seconds(1)) {
      dispatcher.log().summarize_if_due(dispatcher.queued());
      sessions.expire_idle();
      for (const ClientKey& gone : endpoint.forget_departed()) {
        sessions.forget(gone);
        if (const std::size_t dropped = queue.drop(gone))
          spdlog::info("server {}: dropped {} request(s) of a client that has gone", id, dropped);
      }
      endpoint.publish(status());
      last_upkeep = std::chrono::steady_clock::now();
    }
  }
  systemd.stopping();
  spdlog::info("server {} stopping: {} queued request(s) get a shutting-down reply, work in flight finishes", id,
               dispatcher.queued());
  endpoint.withdraw_status();  // first, so that clients stop sending here while the rest is answered
  dispatcher.stop_taking();    // what is queued and what still comes is answered with shutting_down
  endpoint.stop_listening();
  dispatcher.stop();
  spdlog::info("server {} stopped after serving {} request(s)", id, dispatcher.served());
}

}  // namespace eyeplant::server
