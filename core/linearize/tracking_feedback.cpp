#include "eyeplant/linearize/tracking_feedback.hpp"

#include <algorithm>
#include <cstdio>

namespace eyeplant {

std::string tracking_points_violation(const std::vector<TrackingPoint>& points, std::size_t commands) {
  if (!points.empty() && points.size() != commands)
    return "the feedback is not one per point (" + std::to_string(points.size()) + " for " + std::to_string(commands) +
           ")";
  for (std::size_t k = 0; k < points.size(); ++k)
    if (!points[k].planned.r.allFinite() || !points[k].planned.w.allFinite() || !points[k].k.allFinite())
      return "feedback at point " + std::to_string(k) + " is not finite";
  return {};
}

void TrackingFeedback::start(std::vector<TrackingPoint> points, const std::string& why_not) {
  fb_ = std::move(points);
  have_ = false;
  message_.clear();
  on_ = !fb_.empty() && why_not.empty();
  mode_ = on_ ? FeedbackMode::On : FeedbackMode::None;
  if (!fb_.empty() && !why_not.empty()) {
    mode_ = FeedbackMode::OpenLoop;
    message_ = why_not;
  }
}

// Takes the measured state's error when its point has a gain; false (feedback off from here) when it left the region.
bool TrackingFeedback::judge(const MeasuredAt& m) {
  if (m.point >= fb_.size() || fb_[m.point].k.isZero()) return true;
  measured_at_ = m.point;
  dx_ = tracking_error(fb_[m.point].planned, m.state);
  have_ = true;
  const double eta_deg = dx_.head<3>().norm() * kDegPerRad, dw_deg_s = dx_.tail<3>().norm() * kDegPerRad;
  if (dx_.allFinite() && eta_deg <= limits_.region_deg && dw_deg_s <= limits_.region_deg_s) return true;
  char why[200];
  std::snprintf(why, sizeof why,
                "the state left the gains' region at point %zu (%.2f deg, %.0f deg/s off the plan; limits %.1f deg, "
                "%.0f deg/s): open loop for the rest of the trajectory",
                measured_at_, eta_deg, dw_deg_s, limits_.region_deg, limits_.region_deg_s);
  message_ = why;
  on_ = false;
  mode_ = FeedbackMode::OpenLoop;
  ++dropped_;
  return false;
}

Vec6 TrackingFeedback::apply(std::size_t k, const Vec6& command, const MeasuredAt* m) {
  if (!on_ || (m && !judge(*m)) || !have_ || measured_at_ > k || k >= fb_.size()) return command;
  TrackingError predicted = dx_;
  predicted.head<3>() += static_cast<double>(k - measured_at_) * limits_.period_s * dx_.tail<3>();
  Vec6 du = -(fb_[k].k * predicted);
  bool clipped = false;
  for (int i = 0; i < 6; ++i) {
    const double c = std::clamp(du(i), -limits_.max_correction, limits_.max_correction);
    const double u = std::clamp(command(i) + c, limits_.u_min, limits_.u_max);
    clipped = clipped || c != du(i) || u != command(i) + c;
    du(i) = u - command(i);
  }
  clips_ += clipped;
  ++points_;
  return command + du;
}

}  // namespace eyeplant
