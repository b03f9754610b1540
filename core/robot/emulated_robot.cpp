#include "eyeplant/robot/emulated_robot.hpp"

#include <stdexcept>
#include <string>

#include "eyeplant/plant/plant_ranges.hpp"
#include "eyeplant/sim/simulation.hpp"

namespace eyeplant {

EmulatedRobot::EmulatedRobot(const PlantModel& model, const EmulatedRobotOptions& o, const Vec3& start,
                             const Vec6& u_start)
    : opt_(o),
      perturbed_(o.plant ? std::make_unique<PlantModel>(perturbed_plant(model.params(), *o.plant)) : nullptr),
      integrator_(make_integrator(perturbed_ ? *perturbed_ : model)),
      state_(PlantState::at_rest(start)),
      rng_(o.seed),
      motor_noise_(model.params().motor_noise, u_start, 1e3 * model.params().integrator.sample_time,
                   derived_seed(o.seed, 1)) {
  if (o.latency_periods < 0 || o.latency_periods > EmulatedRobotOptions::kMaxLatency)
    throw std::invalid_argument("emulated robot: latency must be 0.." +
                                std::to_string(EmulatedRobotOptions::kMaxLatency) + " periods");
  if (!(o.noise_r >= 0.0 && o.noise_w >= 0.0 && o.noise_motor >= 0.0))
    throw std::invalid_argument("emulated robot: noise SDs must be >= 0");
  applied_.u = u_start;
  line_.fill(applied_);
}

RobotMeasurement EmulatedRobot::step(const RobotCommand& c) {
  // the latency line: what enters now leaves latency_periods later
  line_[head_] = c;
  const std::size_t n = line_.size();
  applied_ = line_[(head_ + n - static_cast<std::size_t>(opt_.latency_periods)) % n];
  head_ = (head_ + 1) % n;

  applied_.u = motor_noise_.next(applied_.u);  // what the motors deliver (and their encoders report)
  integrator_->advance(state_, applied_.u, Vec3::Zero());
  ++periods_;
  if (const std::string why =
          state_range_violation(model().params().ranges, state_,
                                static_cast<double>(periods_) * 1e3 * model().params().integrator.sample_time);
      !why.empty())
    throw std::runtime_error("the emulated robot: " + why);
  model().eval_cables(state_.eye_in_head.toRotationMatrix(), applied_.u, data_);

  RobotMeasurement m;
  m.t_ms = static_cast<double>(periods_) * 1e3 * model().params().integrator.sample_time;
  m.r = state_.eye_rvec();
  m.w = state_.eye_omega_head();
  m.motor = applied_.u;
  m.tension = data_.tension;
  m.command_sequence = applied_.sequence;
  m.command_stamp_ns = applied_.stamp_ns;
  auto noisy = [&](auto& v, double sd) {
    if (sd > 0.0)
      for (Eigen::Index i = 0; i < v.size(); ++i) v(i) += sd * normal_(rng_);
  };
  noisy(m.r, opt_.noise_r);
  noisy(m.w, opt_.noise_w);
  noisy(m.motor, opt_.noise_motor);
  return m;
}

}  // namespace eyeplant
