#include "bridge/feedback.hpp"

namespace eyeplant::bridge {

void TrajectoryFeedback::start(std::vector<wire::MotorTrajectory::Feedback> feedback, std::uint64_t first_sequence,
                               const std::string& why_not) {
  first_ = first_sequence;
  law_.start(std::move(feedback), why_not);
}

Vec6 TrajectoryFeedback::apply(std::size_t k, const Vec6& point, const RobotMeasurement* m) {
  if (!m || m->command_sequence < first_) return law_.apply(k, point, nullptr);
  const MeasuredAt at{static_cast<std::size_t>(m->command_sequence - first_) + 1, {m->r, m->w}};
  return law_.apply(k, point, &at);
}

wire::FeedbackState TrajectoryFeedback::state() const {
  switch (law_.mode()) {
    case FeedbackMode::On:
      return wire::FeedbackState::On;
    case FeedbackMode::OpenLoop:
      return wire::FeedbackState::OpenLoop;
    case FeedbackMode::None:
      break;
  }
  return wire::FeedbackState::None;
}

}  // namespace eyeplant::bridge
