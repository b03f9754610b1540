#include "sessions.hpp"

#include <cmath>

#include "integrate/integrator.hpp"

namespace eyeplant::server {

Sessions::Sessions(PlannerSet& planners, std::chrono::seconds idle) : planners_(planners), idle_(idle) {}

std::size_t Sessions::size() const {
  std::lock_guard lock(m_);
  return sessions_.size();
}

void Sessions::expire_idle() {
  const auto now = std::chrono::steady_clock::now();
  std::lock_guard lock(m_);
  for (auto it = sessions_.begin(); it != sessions_.end();) {
    std::unique_lock busy(it->second->m, std::try_to_lock);
    if (busy && now - it->second->used > idle_) {
      busy.unlock();
      it = sessions_.erase(it);
    } else {
      ++it;
    }
  }
}

StepOutcome Sessions::step(std::uint64_t client, std::uint64_t id, bool surrogate, const Vec3& initial, const std::vector<Vec6>& u) {
  StepOutcome out;
  for (const Vec6& c : u)
    if (!c.allFinite()) {
      out.status = StepStatus::InvalidRequest;
      out.message = "a command is not finite";
      return out;
    }
  const PlantModel& model = planners_.model();
  std::shared_ptr<Session> s;
  {
    std::lock_guard lock(m_);
    if (id == 0) {
      if (!initial.allFinite() || 2.0 * std::atan(initial.norm()) * kDegPerRad > model.params().ranges.runaway_angle_deg) {
        out.status = StepStatus::InvalidRequest;
        out.message = "the initial orientation is not finite or lies beyond ranges.runaway_angle_deg";
        return out;
      }
      s = std::make_shared<Session>();
      s->surrogate = surrogate;
      s->state = PlantState::at_rest(initial);
      if (!surrogate) s->integrator = make_integrator(model);
      s->x0 << initial, Vec3::Zero();
      s->x1 = s->x2 = s->x0;
      id = next_id_++;
      sessions_[{client, id}] = s;
    } else {
      const auto it = sessions_.find({client, id});
      if (it == sessions_.end()) {
        out.status = StepStatus::UnknownSession;
        out.message = "no session " + std::to_string(id) + " for this client (never opened, or expired after " +
                      std::to_string(idle_.count()) + " s idle)";
        return out;
      }
      s = it->second;
    }
  }
  out.session = id;
  std::lock_guard busy(s->m);
  s->used = std::chrono::steady_clock::now();
  if (s->surrogate != surrogate) {
    out.status = StepStatus::InvalidRequest;
    out.message = std::string("session ") + std::to_string(id) + " steps the " + (s->surrogate ? "surrogate" : "physics");
    return out;
  }
  if (surrogate) {
    const NarxModel& net = planners_.surrogate();
    Sample first;
    first.t_ms = s->t_ms;
    first.r = s->x0.head<3>();
    first.omega = s->x0.tail<3>();
    out.states.push_back(first);
    for (const Vec6& c : u) {
      const Vec6 next = net.predict(s->x0, s->x1, s->x2, c);
      s->x2 = s->x1;
      s->x1 = s->x0;
      s->x0 = next;
      s->t_ms += net.step_ms;
      Sample x;
      x.t_ms = s->t_ms;
      x.r = next.head<3>();
      x.omega = next.tail<3>();
      out.states.push_back(x);
    }
    return out;
  }
  Trajectory t = simulate(*s->integrator, s->state, u);
  for (Sample& x : t.samples) x.t_ms += s->t_ms;
  s->t_ms += 1e3 * model.params().integrator.sample_time * static_cast<double>(t.samples.size() - 1);
  s->state = t.final_state;
  out.states = std::move(t.samples);
  if (!t.ok()) {
    out.status = StepStatus::Runaway;
    out.message = t.message;
  }
  return out;
}

}  // namespace eyeplant::server
