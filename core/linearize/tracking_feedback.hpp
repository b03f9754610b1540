// Feedback along a plan (issue 31): each command of a plan that carries gains is corrected by the tracking error of
// the newest measured state, u = u_bar - K_k dx (tracking_lqr.hpp). The measured state belongs to a plan point (the
// state before its command; a robot's bridge says which by the command it had applied, so its latency is measured,
// not assumed) and is compared with the state planned there, then predicted forward to point k at its velocity
// error (eta + L dt dw, L the points since). A point whose gain is zero is played as it is, and a state measured at it
// is neither used nor judged (the settle that brings a robot's eye to a plan's start). The correction is clipped to
// max_correction per motor and the result to the motor range, each clip counted. When the state leaves the
// linearization's region (|eta| or |dw| beyond the limits), feedback is off for the rest of the plan (open loop), and
// message() says where and how far. One law for the robot's bridge and the server's step sessions.
#pragma once

#include <string>
#include <vector>

#include "eyeplant/linearize/tracking_lqr.hpp"

namespace eyeplant {

// A plan point played with feedback: the state planned at it and the gain on the tracking error there.
struct TrackingPoint {
  TrackedState planned;
  TrackingGain k = TrackingGain::Zero();
};

// Why `points` cannot correct `commands` commands (neither empty nor one per command, or a number not finite), or
// empty.
std::string tracking_points_violation(const std::vector<TrackingPoint>& points, std::size_t commands);

struct TrackingFeedbackLimits {
  double max_correction = 0.5;  // rad per motor: ten times the LQR's accepted 0.05 rad (TrackingWeights)
  double region_deg = 3.0;      // an orientation error this large is no small deviation from a plan
  double region_deg_s = 300.0;  // a velocity error this large is no small deviation from a plan
  double u_min = 0.0, u_max = 8.0;
  double period_s = 1e-3;
};

// A state measured at plan point `point` (before its command took effect).
struct MeasuredAt {
  std::size_t point = 0;
  TrackedState state;
};

enum class FeedbackMode { None, On, OpenLoop };

class TrackingFeedback {
 public:
  explicit TrackingFeedback(const TrackingFeedbackLimits& limits) : limits_(limits) {}
  // A new plan: `points` empty (open loop) or one per command. `why_not` non-empty: it carries gains but cannot be
  // corrected (mode OpenLoop, the message says why).
  void start(std::vector<TrackingPoint> points, const std::string& why_not = {});
  void stop() { on_ = false; }
  // Command k corrected (or as it is when feedback is off or nothing was measured at or before k yet); `measured`
  // is the newest measurement since the last call, or null.
  Vec6 apply(std::size_t k, const Vec6& command, const MeasuredAt* measured);

  FeedbackMode mode() const { return mode_; }
  const std::string& message() const { return message_; }
  std::uint64_t points() const { return points_; }  // commands corrected
  std::uint64_t clips() const { return clips_; }    // of those, clipped
  std::uint64_t dropped() const { return dropped_; }

 private:
  bool judge(const MeasuredAt& m);
  TrackingFeedbackLimits limits_;
  std::vector<TrackingPoint> fb_;
  bool on_ = false, have_ = false;
  std::size_t measured_at_ = 0;  // the plan point the newest measured state belongs to
  TrackingError dx_ = TrackingError::Zero();
  FeedbackMode mode_ = FeedbackMode::None;
  std::string message_;
  std::uint64_t points_ = 0, clips_ = 0, dropped_ = 0;
};

}  // namespace eyeplant
