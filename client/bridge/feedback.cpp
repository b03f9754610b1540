#include "bridge/feedback.hpp"

#include <algorithm>
#include <cstdio>

namespace eyeplant::bridge {

void TrajectoryFeedback::start(std::vector<wire::MotorTrajectory::Feedback> feedback, std::uint64_t first_sequence,
                               const std::string& why_not) {
  fb_ = std::move(feedback);
  first_ = first_sequence;
  have_ = false;
  message_.clear();
  on_ = !fb_.empty() && why_not.empty();
  state_ = on_ ? wire::FeedbackState::On : wire::FeedbackState::None;
  if (!fb_.empty() && !why_not.empty()) {
    state_ = wire::FeedbackState::OpenLoop;
    message_ = why_not;
  }
}

Vec6 TrajectoryFeedback::apply(std::size_t k, const Vec6& point, const RobotMeasurement* m) {
  if (!on_) return point;
  // the state measured after point j was applied is the one planned before point j + 1
  // (a point without a gain, e.g. the settle that brings the eye to a plan's start, is played open loop: its state
  // is neither used nor judged)
  if (m && m->command_sequence >= first_ && m->command_sequence - first_ + 1 < fb_.size() &&
      !fb_[static_cast<std::size_t>(m->command_sequence - first_) + 1].k.isZero()) {
    measured_at_ = static_cast<std::size_t>(m->command_sequence - first_) + 1;
    dx_ = tracking_error(fb_[measured_at_].planned, {m->r, m->w});
    have_ = true;
    const double eta_deg = dx_.head<3>().norm() * kDegPerRad, dw_deg_s = dx_.tail<3>().norm() * kDegPerRad;
    if (!dx_.allFinite() || eta_deg > limits_.region_deg || dw_deg_s > limits_.region_deg_s) {
      char why[200];
      std::snprintf(
          why, sizeof why,
          "the state left the gains' region at point %zu (%.2f deg, %.0f deg/s off the plan; limits %.1f deg, "
          "%.0f deg/s): open loop for the rest of the trajectory",
          measured_at_, eta_deg, dw_deg_s, limits_.region_deg, limits_.region_deg_s);
      message_ = why;
      on_ = false;
      state_ = wire::FeedbackState::OpenLoop;
      ++dropped_;
      return point;
    }
  }
  if (!have_ || measured_at_ > k) return point;
  TrackingError predicted = dx_;
  predicted.head<3>() += static_cast<double>(k - measured_at_) * limits_.period_s * dx_.tail<3>();
  Vec6 du = -(fb_[k].k * predicted);
  bool clipped = false;
  for (int i = 0; i < 6; ++i) {
    const double c = std::clamp(du(i), -limits_.max_correction, limits_.max_correction);
    const double u = std::clamp(point(i) + c, limits_.u_min, limits_.u_max);
    clipped = clipped || c != du(i) || u != point(i) + c;
    du(i) = u - point(i);
  }
  clips_ += clipped;
  ++points_;
  return point + du;
}

}  // namespace eyeplant::bridge
