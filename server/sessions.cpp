#include "sessions.hpp"

#include "eyeplant/plant/plant_config.hpp"
#include "eyeplant/plant/plant_ranges.hpp"

namespace eyeplant::server {

using wire::ReplyStatus;

Sessions::Sessions(std::chrono::seconds idle, std::size_t per_client) : idle_(idle), per_client_(per_client) {}

std::size_t Sessions::size() const {
  std::lock_guard lock(m_);
  return sessions_.size();
}

void Sessions::expire_idle() {
  const auto now = std::chrono::steady_clock::now();
  std::lock_guard lock(m_);
  std::erase_if(sessions_, [&](const auto& kv) {
    std::unique_lock busy(kv.second->m, std::try_to_lock);
    return busy && now - kv.second->used > idle_;
  });
}

void Sessions::forget(const ClientKey& client) {
  std::lock_guard lock(m_);
  std::erase_if(sessions_, [&](const auto& kv) { return kv.first.first == client; });
}

std::shared_ptr<Sessions::Session> Sessions::open(const ClientKey& client, const std::shared_ptr<PlannerSet>& plant,
                                                  bool surrogate, const Vec3& initial, std::uint64_t& id) {
  auto s = std::make_shared<Session>();
  s->plant = plant;
  s->surrogate = surrogate;
  s->state = PlantState::at_rest(initial);
  if (surrogate)
    s->narx.emplace((Vec6() << initial, Vec3::Zero()).finished());
  else
    s->integrator = make_integrator(plant->model());
  std::lock_guard lock(m_);
  const auto held =
      std::count_if(sessions_.begin(), sessions_.end(), [&](const auto& kv) { return kv.first.first == client; });
  if (static_cast<std::size_t>(held) >= per_client_) return nullptr;
  id = next_id_++;
  sessions_[{client, id}] = s;
  return s;
}

std::shared_ptr<Sessions::Session> Sessions::find(const ClientKey& client, std::uint64_t id) const {
  std::lock_guard lock(m_);
  const auto it = sessions_.find({client, id});
  return it == sessions_.end() ? nullptr : it->second;
}

StepOutcome Sessions::step(const ClientKey& client, std::uint64_t id, bool surrogate, const Vec3& initial,
                           const std::vector<Vec6>& u, const std::shared_ptr<PlannerSet>& plant,
                           std::uint64_t noise_seed, const std::vector<TrackingPoint>& feedback) {
  StepOutcome out;
  if (std::string why = !feedback.empty() && surrogate ? "feedback steps the physics only (a surrogate session's "
                                                         "3 ms steps are not the gains' 1 ms samples)"
                                                       : tracking_points_violation(feedback, u.size());
      !why.empty()) {
    out.status = ReplyStatus::InvalidRequest;
    out.message = why + "; nothing was stepped";
    return out;
  }
  const RangeParams& ranges = plant->model().params().ranges;
  for (std::size_t k = 0; k < u.size(); ++k)
    if (std::string why = command_range_violation(ranges, u[k]); !why.empty()) {
      out.status = ReplyStatus::InvalidRequest;
      out.message = "command " + std::to_string(k) + ": " + why + "; nothing was stepped";
      return out;
    }
  std::shared_ptr<Session> s;
  if (id == 0) {
    if (std::string why = orientation_range_violation(ranges, initial, "the initial"); !why.empty()) {
      out.status = ReplyStatus::InvalidRequest;
      out.message = why;
      return out;
    }
    if (surrogate) plant->surrogate();  // loaded before the session counts (the dispatcher waits for a training)
    if ((s = open(client, plant, surrogate, initial, id)))
      s->noise_seed = noise_seed;
    else {
      out.status = ReplyStatus::OverLimit;
      out.message = "this client holds " + std::to_string(per_client_) +
                    " open sessions, the most a client may; reuse one or let one expire (" +
                    std::to_string(idle_.count()) + " s idle)";
      return out;
    }
  } else if (!(s = find(client, id))) {
    out.status = ReplyStatus::UnknownSession;
    out.message = "no session " + std::to_string(id) + " for this client (never opened by it, or expired after " +
                  std::to_string(idle_.count()) + " s idle)";
    return out;
  }
  out.session = id;
  std::lock_guard busy(s->m);
  s->used = std::chrono::steady_clock::now();
  if (s->surrogate != surrogate) {
    out.status = ReplyStatus::InvalidRequest;
    out.message = "session " + std::to_string(id) + " steps the " + (s->surrogate ? "surrogate" : "physics");
    return out;
  }
  if (s->plant != plant &&
      plant_config_hash(s->plant->model().params()) != plant_config_hash(plant->model().params())) {
    out.status = ReplyStatus::InvalidRequest;
    out.message = "session " + std::to_string(id) + " steps plant " + plant_hash(s->plant->model().params()) +
                  "; a request for it names another";
    return out;
  }
  const MotorNoiseParams& noise = s->plant->model().params().motor_noise;
  if (noise.on() && !u.empty() && !s->noise) {
    const double step_ms =
        surrogate ? s->plant->surrogate().step_ms : 1e3 * s->plant->model().params().integrator.sample_time;
    s->noise.emplace(noise, u.front(), step_ms, s->noise_seed);
  }
  if (!surrogate) {
    step_physics(*s, u, feedback, out);
    return out;
  }
  if (!s->noise) {
    step_surrogate(*s, u, out);
    return out;
  }
  std::vector<Vec6> delivered(u.size());
  for (std::size_t k = 0; k < u.size(); ++k) delivered[k] = s->noise->next(u[k]);
  step_surrogate(*s, delivered, out);
  return out;
}

void Sessions::step_physics(Session& s, const std::vector<Vec6>& u, const std::vector<TrackingPoint>& feedback,
                            StepOutcome& out) {
  const PlantParams& p = s.plant->model().params();
  TrackingFeedbackLimits limits;
  limits.u_min = p.ranges.motor_min - p.ranges.command_margin;  // the commands the plant accepts
  limits.u_max = p.ranges.motor_max + p.ranges.command_margin;
  limits.period_s = p.integrator.sample_time;
  TrackingFeedback law(limits);
  law.start(feedback);
  // each command corrected on the state before it (nothing between the state and the command: no latency), then
  // delivered by the noisy motors
  CommandLaw applied;
  if (!feedback.empty() || s.noise)
    applied = [&](std::size_t k, const PlantState& x, const Vec6& c) {
      const MeasuredAt at{k, {x.eye_rvec(), x.eye_omega_head()}};
      const Vec6 corrected = feedback.empty() ? c : law.apply(k, c, &at);
      return s.noise ? s.noise->next(corrected) : corrected;
    };
  Trajectory t = simulate(*s.integrator, s.state, u, {}, {}, applied);
  out.feedback_steps = law.points();
  out.feedback_clips = law.clips();
  if (law.mode() == FeedbackMode::OpenLoop) out.message = law.message();
  for (Sample& x : t.samples) x.t_ms += s.t_ms;
  s.t_ms += 1e3 * s.plant->model().params().integrator.sample_time * static_cast<double>(t.samples.size() - 1);
  s.state = t.final_state;
  out.states = std::move(t.samples);
  if (!t.ok()) {  // the states up to there are kept; the session stays at the last state in range
    out.status = ReplyStatus::OutOfRange;
    out.message = t.message;
  }
}

void Sessions::step_surrogate(Session& s, const std::vector<Vec6>& u, StepOutcome& out) {
  const NarxModel& net = s.plant->surrogate();
  auto sample = [](const NarxStepper& n) {
    Sample x;
    x.t_ms = n.t_ms();
    x.r = n.state().head<3>();
    x.omega = n.state().tail<3>();
    return x;
  };
  const RangeParams& ranges = s.plant->model().params().ranges;
  out.states.push_back(sample(*s.narx));
  for (const Vec6& c : u) {
    const NarxStepper before = *s.narx;
    s.narx->step(net, c);
    const Vec3 r = s.narx->state().head<3>();
    if (!s.narx->state().allFinite() || !orientation_in_range(ranges, r)) {
      *s.narx = before;  // the session stays where the surrogate was still in range
      out.status = ReplyStatus::OutOfRange;
      out.message = "the surrogate left the configured range at t = " +
                    std::to_string(static_cast<int>(before.t_ms() + net.step_ms)) + " ms: " +
                    (s.narx->state().allFinite() ? orientation_range_violation(ranges, r, "the orientation")
                                                 : "its state is no longer finite");
      return;
    }
    out.states.push_back(sample(*s.narx));
  }
}

}  // namespace eyeplant::server
