#include "bridge/trajectory_player.hpp"

namespace eyeplant::bridge {

void TrajectoryPlayer::take(const ChunkFrame& c) {
  if (c.id != id_ && c.first_point == 0 && c.total > 0) {  // a new trajectory preempts the one before
    if (active()) ++totals_.aborted;
    id_ = c.id;
    first_sequence_ = c.first_sequence;
    total_ = c.total;
    lead_ = c.lead;
    received_ = played_ = underruns_ = 0;
    waited_ = 0;
    state_ = ReportFrame::Waiting;
    ++totals_.trajectories;
  }
  // in order, of the trajectory waiting or playing, within its length and the buffer's room; else dropped
  if (c.id != id_ || !active() || c.first_point != received_ || received_ + c.n > total_ ||
      received_ + c.n > played_ + ring_.size()) {
    ++totals_.chunks_dropped;
    return;
  }
  for (std::size_t k = 0; k < c.n; ++k) ring_[(received_ + k) % ring_.size()] = c.u[k];
  received_ += c.n;
}

void TrajectoryPlayer::command_came() {
  if (!active()) return;
  state_ = ReportFrame::Aborted;
  ++totals_.aborted;
}

std::optional<RobotCommand> TrajectoryPlayer::tick() {
  if (state_ == ReportFrame::Waiting && ++waited_ >= lead_) state_ = ReportFrame::Playing;
  if (state_ != ReportFrame::Playing) return std::nullopt;
  if (played_ == received_) {  // the point is not here yet
    ++underruns_;
    ++totals_.underruns;
    return std::nullopt;
  }
  RobotCommand c{ring_[played_ % ring_.size()], first_sequence_ + played_, 0};
  ++totals_.points;
  if (++played_ == total_) state_ = ReportFrame::Done;
  return c;
}

ReportFrame TrajectoryPlayer::report() const {
  ReportFrame r;
  r.id = id_;
  r.received = received_;
  r.played = played_;
  r.underruns = underruns_;
  r.state = state_;
  return r;
}

}  // namespace eyeplant::bridge
