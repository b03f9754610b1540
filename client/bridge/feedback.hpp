// Feedback on the bridge's clock (issue 31): the law of linearize/tracking_feedback.hpp on a trajectory's points, the
// measured state placed by the command sequence it names: the state measured after point j was applied is the one
// planned at point j + 1 (so the motors' latency is measured, not assumed); a measurement of another trajectory, or
// of the stream before it, is not used. The safety filter then takes each result as any command.
#pragma once

#include <string>
#include <vector>

#include "eyeplant/linearize/tracking_feedback.hpp"
#include "eyeplant/wire/robot_convert.hpp"

namespace eyeplant::bridge {

using FeedbackLimits = TrackingFeedbackLimits;

class TrajectoryFeedback {
 public:
  explicit TrajectoryFeedback(const FeedbackLimits& limits) : law_(limits) {}
  // A new trajectory: `feedback` empty (open loop) or one per point, reported under first_sequence + k. `why_not`
  // non-empty: it carries gains but cannot be corrected here (said on the status).
  void start(std::vector<wire::MotorTrajectory::Feedback> feedback, std::uint64_t first_sequence,
             const std::string& why_not = {});
  void stop() { law_.stop(); }
  // Point k corrected; `measured` is the newest measurement since the last call, or null.
  Vec6 apply(std::size_t k, const Vec6& point, const RobotMeasurement* measured);

  wire::FeedbackState state() const;
  const std::string& message() const { return law_.message(); }
  std::uint64_t points() const { return law_.points(); }
  std::uint64_t clips() const { return law_.clips(); }
  std::uint64_t dropped() const { return law_.dropped(); }

 private:
  TrackingFeedback law_;
  std::uint64_t first_ = 0;
};

}  // namespace eyeplant::bridge
