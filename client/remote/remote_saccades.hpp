// Paradigm runs through the servers: the SaccadeService of core/experiments over a RemoteClient, so that `eyeplant
// batch` and `eyeplant sweep` run the same paradigm code as `eyeplant experiment`, with every saccade planned and
// executed on a server's physics.
#pragma once

#include "eyeplant/experiments/saccade_service.hpp"
#include "eyeplant/experiments/stimulation.hpp"
#include "eyeplant/remote/remote_client.hpp"

namespace eyeplant::client {

class RemoteSaccades final : public SaccadeService {
 public:
  // `plant`: a plant configuration (JSON) every request carries, or empty for each server's own plant.
  RemoteSaccades(RemoteClient& client, std::string planner, int in_flight, std::string plant = {});
  void run(const std::vector<PlanRequest>& requests, const Done& done) override;

 private:
  RemoteClient& client_;
  std::string planner_, plant_;
  int in_flight_;
};

// A physics run (the stimulation experiments') on a server: a step session of its own on the plant (JSON; empty:
// the server's own).
PhysicsRun remote_physics(RemoteClient& client, std::string plant = {});

}  // namespace eyeplant::client
