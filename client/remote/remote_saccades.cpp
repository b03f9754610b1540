#include "eyeplant/remote/remote_saccades.hpp"

#include <stdexcept>

namespace eyeplant::client {

RemoteSaccades::RemoteSaccades(RemoteClient& client, std::string planner, int in_flight, std::string plant)
    : client_(client), planner_(std::move(planner)), plant_(std::move(plant)), in_flight_(in_flight) {}

void RemoteSaccades::run(const std::vector<PlanRequest>& requests, const Done& done) {
  client_.plan_all(
      requests, planner_, in_flight_, [&](const RemotePlan& p) { done(p.index, p.saccade, p.server_id); }, {}, plant_);
}

PhysicsRun remote_physics(RemoteClient& c, std::string plant) {
  return [&c, plant = std::move(plant)](const Vec3& start, const std::vector<Vec6>& u) {
    const std::vector<std::string> servers = c.live_servers();
    if (servers.empty()) throw std::runtime_error("no server is live for a physics run");
    const wire::StepAnswer a = c.step(servers.front(), 0, false, start, u, plant);
    Trajectory t;
    t.samples = a.states;
    if (a.status != wire::ReplyStatus::Ok) {
      t.status = RunStatus::Runaway;
      t.message = std::string(wire::to_string(a.status)) + ": " + a.message;
    }
    return t;
  };
}

}  // namespace eyeplant::client
