#include "sessions.hpp"

#include "plant/plant_ranges.hpp"

namespace eyeplant::server {

using wire::ReplyStatus;

Sessions::Sessions(PlannerSet& planners, std::chrono::seconds idle) : planners_(planners), idle_(idle) {}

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

std::shared_ptr<Sessions::Session> Sessions::open(const ClientKey& client, bool surrogate, const Vec3& initial, std::uint64_t& id) {
  auto s = std::make_shared<Session>();
  s->surrogate = surrogate;
  s->state = PlantState::at_rest(initial);
  if (surrogate) s->narx.emplace((Vec6() << initial, Vec3::Zero()).finished());
  else s->integrator = make_integrator(planners_.model());
  std::lock_guard lock(m_);
  id = next_id_++;
  sessions_[{client, id}] = s;
  return s;
}

std::shared_ptr<Sessions::Session> Sessions::find(const ClientKey& client, std::uint64_t id) const {
  std::lock_guard lock(m_);
  const auto it = sessions_.find({client, id});
  return it == sessions_.end() ? nullptr : it->second;
}

StepOutcome Sessions::step(const ClientKey& client, std::uint64_t id, bool surrogate, const Vec3& initial, const std::vector<Vec6>& u) {
  StepOutcome out;
  for (const Vec6& c : u)
    if (!c.allFinite()) {
      out.status = ReplyStatus::InvalidRequest;
      out.message = "a command is not finite";
      return out;
    }
  const RangeParams& ranges = planners_.model().params().ranges;
  std::shared_ptr<Session> s;
  if (id == 0) {
    if (std::string why = orientation_range_violation(ranges, initial, "the initial"); !why.empty()) {
      out.status = ReplyStatus::InvalidRequest;
      out.message = why;
      return out;
    }
    if (surrogate) planners_.surrogate();  // loaded (or trained) before the session counts
    s = open(client, surrogate, initial, id);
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
  if (surrogate) step_surrogate(*s, u, out);
  else step_physics(*s, u, out);
  return out;
}

void Sessions::step_physics(Session& s, const std::vector<Vec6>& u, StepOutcome& out) {
  Trajectory t = simulate(*s.integrator, s.state, u);
  for (Sample& x : t.samples) x.t_ms += s.t_ms;
  s.t_ms += 1e3 * planners_.model().params().integrator.sample_time * static_cast<double>(t.samples.size() - 1);
  s.state = t.final_state;
  out.states = std::move(t.samples);
  if (!t.ok()) {
    out.status = ReplyStatus::OutOfRange;
    out.message = t.message;
  }
}

void Sessions::step_surrogate(Session& s, const std::vector<Vec6>& u, StepOutcome& out) {
  const NarxModel& net = planners_.surrogate();
  auto sample = [](const NarxStepper& n) {
    Sample x;
    x.t_ms = n.t_ms();
    x.r = n.state().head<3>();
    x.omega = n.state().tail<3>();
    return x;
  };
  out.states.push_back(sample(*s.narx));
  for (const Vec6& c : u) {
    s.narx->step(net, c);
    out.states.push_back(sample(*s.narx));
  }
}

}  // namespace eyeplant::server
