// Step sessions: each keeps its own plant (or surrogate) state between step requests. A session belongs to the
// participant that opened it, as DDS identifies that participant (its GUID), not to a number the client
// writes; it expires when idle, and a participant holds a bounded number. Every command and initial state is
// checked against the plant's ranges (plant/plant_ranges.hpp) before it is stepped, and a state that leaves the
// range ends the request with out_of_range and the states up to there. No DDS in here.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "eyeplant/integrate/integrator.hpp"
#include "eyeplant/linearize/tracking_feedback.hpp"
#include "eyeplant/planners/planner_set.hpp"
#include "eyeplant/sim/motor_noise.hpp"
#include "eyeplant/sim/simulation.hpp"
#include "eyeplant/surrogate/narx_stepper.hpp"
#include "eyeplant/wire/service/status.hpp"

namespace eyeplant::server {

// The identity of a requesting participant (the 16 bytes of its DDS GUID).
using ClientKey = std::array<std::uint8_t, 16>;

struct StepOutcome {
  wire::ReplyStatus status = wire::ReplyStatus::Ok;
  std::string message;
  std::uint64_t session = 0;
  std::vector<Sample> states;                            // the state before the first command, then one per command
  std::uint64_t feedback_steps = 0, feedback_clips = 0;  // commands the feedback corrected, and of those clipped
};

class Sessions {
 public:
  // `per_client`: the sessions one participant may hold open at once.
  Sessions(std::chrono::seconds idle, std::size_t per_client = 64);
  // session 0 opens a new one on `plant` at rest at `initial` (physics: 1 ms steps; surrogate: its 3 ms steps, the
  // surrogate loaded first); an open session steps on the plant it was opened on, which `plant` must be.
  // A plant with motor noise steps the commands as its noisy motors deliver them, around the session's first
  // command, drawn from `noise_seed` (a new session's; the draw continues across the session's requests).
  // `feedback` (physics sessions; empty or one per command, a plan reply's gains) corrects each command on the
  // session's own state before it, u = command - K dx (linearize/tracking_feedback.hpp, clipped to the plant's command
  // range), ahead of the motor noise; a state that leaves the gains' region steps the rest open loop and the message
  // says so.
  StepOutcome step(const ClientKey& client, std::uint64_t session, bool surrogate, const Vec3& initial,
                   const std::vector<Vec6>& u, const std::shared_ptr<PlannerSet>& plant, std::uint64_t noise_seed = 1,
                   const std::vector<TrackingPoint>& feedback = {});
  void expire_idle();
  // Ends every session of a participant that has gone.
  void forget(const ClientKey& client);
  std::size_t size() const;

 private:
  struct Session {
    std::mutex m;
    std::shared_ptr<PlannerSet> plant;
    bool surrogate = false;
    PlantState state;                        // physics
    std::unique_ptr<Integrator> integrator;  // the session's workspace over the shared model (physics sessions)
    std::optional<NarxStepper> narx;         // surrogate sessions
    std::uint64_t noise_seed = 1;
    std::optional<MotorNoise> noise;  // made at the first command, the resting command it draws around
    double t_ms = 0.0;
    std::chrono::steady_clock::time_point used;
  };
  // Empty when the participant holds its limit of sessions.
  std::shared_ptr<Session> open(const ClientKey& client, const std::shared_ptr<PlannerSet>& plant, bool surrogate,
                                const Vec3& initial, std::uint64_t& id);
  std::shared_ptr<Session> find(const ClientKey& client, std::uint64_t id) const;
  void step_physics(Session& s, const std::vector<Vec6>& u, const std::vector<TrackingPoint>& feedback,
                    StepOutcome& out);
  void step_surrogate(Session& s, const std::vector<Vec6>& u, StepOutcome& out);

  std::chrono::seconds idle_;
  std::size_t per_client_;
  mutable std::mutex m_;
  std::map<std::pair<ClientKey, std::uint64_t>, std::shared_ptr<Session>> sessions_;
  std::uint64_t next_id_ = 1;
};

}  // namespace eyeplant::server
