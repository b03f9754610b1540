// Step sessions: each keeps its own plant (or surrogate) state between step requests; a session
// belongs to the client that opened it, and expires when idle.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "integrate/integrator.hpp"
#include "planners/planner_set.hpp"
#include "sim/simulation.hpp"

namespace eyeplant::server {

enum class StepStatus { Ok, InvalidRequest, UnknownSession, Runaway };

struct StepOutcome {
  StepStatus status = StepStatus::Ok;
  std::string message;
  std::uint64_t session = 0;
  std::vector<Sample> states;  // the state before the first command, then one per command
};

class Sessions {
 public:
  Sessions(PlannerSet& planners, std::chrono::seconds idle);
  // session 0 opens a new one at rest at `initial` (physics: 1 ms steps; surrogate: its 3 ms steps).
  StepOutcome step(std::uint64_t client, std::uint64_t session, bool surrogate, const Vec3& initial, const std::vector<Vec6>& u);
  void expire_idle();
  std::size_t size() const;

 private:
  struct Session {
    std::mutex m;
    bool surrogate = false;
    PlantState state;  // physics
    std::unique_ptr<Integrator> integrator;  // the session's workspace over the shared model (physics sessions)
    Vec6 x0, x1, x2;   // surrogate history x_k, x_{k-1}, x_{k-2}
    double t_ms = 0.0;
    std::chrono::steady_clock::time_point used;
  };
  PlannerSet& planners_;
  std::chrono::seconds idle_;
  mutable std::mutex m_;
  std::map<std::pair<std::uint64_t, std::uint64_t>, std::shared_ptr<Session>> sessions_;
  std::uint64_t next_id_ = 1;
};

}  // namespace eyeplant::server
