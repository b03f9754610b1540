#include "remote/remote_saccades.hpp"

namespace eyeplant::client {

RemoteSaccades::RemoteSaccades(RemoteClient& client, std::string planner, int in_flight, std::string plant)
    : client_(client), planner_(std::move(planner)), plant_(std::move(plant)), in_flight_(in_flight) {}

void RemoteSaccades::run(const std::vector<PlanRequest>& requests, const Done& done) {
  client_.plan_all(requests, planner_, in_flight_, [&](const RemotePlan& p) { done(p.index, p.saccade, p.server_id); }, {}, plant_);
}

}  // namespace eyeplant::client
