// Feedback on the bridge's clock (issue 31): each point of a trajectory that carries gains is corrected by the
// tracking error of the newest measured state, u = point - K_k dx (linearize/tracking_lqr.hpp). The measured state
// belongs to the point its command_sequence names (the motors' latency is measured so, not assumed): it is compared
// with the state planned after that point and predicted forward to point k at its measured velocity error
// (eta + L dt dw, L the periods since). A point whose gain is zero is played as it is, and the state measured after
// the point before it is neither used nor judged (the settle that brings the eye to a plan's start). The correction is
// clipped to max_correction per motor and the result to the motor range, each clip counted; the safety filter then
// takes the result as any command. When the state leaves the linearization's region (|eta| or |dw| beyond the limits),
// feedback is off for the rest of the trajectory (open loop), and the status says so.
#pragma once

#include <string>
#include <vector>

#include "wire/robot_convert.hpp"

namespace eyeplant::bridge {

struct FeedbackLimits {
  double max_correction = 0.5;  // rad per motor: ten times the LQR's accepted 0.05 rad (tracking_lqr.hpp)
  double region_deg = 3.0;      // an orientation error this large is no small deviation from a plan
  double region_deg_s = 300.0;  // a velocity error this large is no small deviation from a plan
  double u_min = 0.0, u_max = 8.0;
  double period_s = 1e-3;
};

class TrajectoryFeedback {
 public:
  explicit TrajectoryFeedback(const FeedbackLimits& limits) : limits_(limits) {}
  // A new trajectory: `feedback` empty (open loop) or one per point, reported under first_sequence + k. `why_not`
  // non-empty: it carries gains but cannot be corrected here (said on the status).
  void start(std::vector<wire::MotorTrajectory::Feedback> feedback, std::uint64_t first_sequence,
             const std::string& why_not = {});
  void stop() { on_ = false; }
  // Point k corrected (or as it is when feedback is off or no measured state belongs to the trajectory yet);
  // `measured` is the newest measurement since the last call, or null.
  Vec6 apply(std::size_t k, const Vec6& point, const RobotMeasurement* measured);

  wire::FeedbackState state() const { return state_; }
  const std::string& message() const { return message_; }
  std::uint64_t points() const { return points_; }
  std::uint64_t clips() const { return clips_; }
  std::uint64_t dropped() const { return dropped_; }

 private:
  FeedbackLimits limits_;
  std::vector<wire::MotorTrajectory::Feedback> fb_;
  std::uint64_t first_ = 0;
  bool on_ = false, have_ = false;
  std::size_t measured_at_ = 0;  // the plan index the newest measured state belongs to
  TrackingError dx_ = TrackingError::Zero();
  wire::FeedbackState state_ = wire::FeedbackState::None;
  std::string message_;
  std::uint64_t points_ = 0, clips_ = 0, dropped_ = 0;
};

}  // namespace eyeplant::bridge
