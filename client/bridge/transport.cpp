#include "bridge/transport.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace eyeplant::bridge {

EmulatedTransport::EmulatedTransport(const PlantModel& model, const EmulatedRobotOptions& o, const Vec6& hold)
    : robot_(model, o, Vec3::Zero(), hold) {}

void EmulatedTransport::send(const RobotCommand& c) {
  pending_ = robot_.step(c);
  has_pending_ = true;
}

void EmulatedTransport::receive(std::vector<RobotMeasurement>& out) {
  if (has_pending_) out.push_back(pending_);
  has_pending_ = false;
}

SerialTransport::SerialTransport(const std::string& device)
    : device_(device), port_(std::make_unique<SerialPort>(device)) {}

SerialPort& SerialTransport::line() {
  if (!port_) {
    const auto now = std::chrono::steady_clock::now();
    if (now < next_attempt_)
      throw std::runtime_error("the serial line " + device_ + " is down (reopening it every 0.5 s)");
    next_attempt_ = now + std::chrono::milliseconds(500);
    port_ = std::make_unique<SerialPort>(device_);  // throws while the device is not there
    rejected_before_ += parser_.counters().rejected();
    parser_ = FrameParser();  // a new line starts mid-stream
  }
  return *port_;
}

void SerialTransport::write(const FrameBytes& bytes, std::size_t n) {
  SerialPort& port = line();
  if (!port.write_all(std::span<const std::uint8_t>(bytes.data(), n))) {
    port_.reset();
    throw std::runtime_error("the serial line " + device_ + " takes no more bytes");
  }
}

void SerialTransport::send(const RobotCommand& c) {
  CommandFrame f;
  f.sequence = ++frame_sequence_;
  f.command_sequence = static_cast<std::uint32_t>(c.sequence);
  f.u = c.u;
  stamps_[c.sequence % stamps_.size()] = c.stamp_ns;
  if (c.sequence > last_command_sequence_) last_command_sequence_ = c.sequence;
  FrameBytes bytes;
  write(bytes, encode(f, bytes));
}

void SerialTransport::start_trajectory(RobotTrajectory t) {
  for (std::size_t k = 0; k < t.points.size(); ++k) stamps_[(t.first_sequence + k) % stamps_.size()] = t.stamp_ns;
  last_command_sequence_ = std::max(last_command_sequence_, t.first_sequence + t.points.size() - 1);
  traj_ = std::move(t);
  ++traj_id_;
  next_point_ = stalls_ = received_at_last_pump_ = 0;
  progress_ = {};
}

void SerialTransport::pump() {
  if (!traj_) return;
  // the robot has received nothing more for kStallPeriods periods while more was sent: lost on the line, from there
  // again
  const bool stalled =
      progress_.known && progress_.received == received_at_last_pump_ && progress_.received < next_point_;
  stalls_ = stalled ? stalls_ + 1 : 0;
  received_at_last_pump_ = progress_.received;
  if (stalls_ >= kStallPeriods) next_point_ = progress_.received, stalls_ = 0;
  const auto total = static_cast<std::uint32_t>(traj_->points.size());
  const std::uint32_t room =
      std::min<std::uint32_t>(total, progress_.played + static_cast<std::uint32_t>(kTrajectoryBuffer));
  for (std::size_t c = 0; c < kChunksPerPeriod && next_point_ < room; ++c) {
    ChunkFrame f;
    f.sequence = ++frame_sequence_;
    f.id = traj_id_;
    f.first_sequence = static_cast<std::uint32_t>(traj_->first_sequence);
    f.total = total;
    f.lead = traj_->lead_periods;
    f.first_point = next_point_;
    f.n = static_cast<std::uint8_t>(std::min<std::uint32_t>(kChunkPoints, room - next_point_));
    for (std::size_t k = 0; k < f.n; ++k) f.u[k] = traj_->points[next_point_ + k];
    FrameBytes bytes;
    write(bytes, encode(f, bytes));
    next_point_ += f.n;
  }
}

void SerialTransport::take_report(const ReportFrame& r) {
  if (!traj_ || r.id != traj_id_) return;
  progress_ = {true, r.received, r.played, r.underruns, r.state};
}

void SerialTransport::receive(std::vector<RobotMeasurement>& out) {
  if (!port_) return;
  std::array<std::uint8_t, 1024> buf;
  std::size_t n = 0;
  for (;;) {
    try {
      n = port_->read_some(buf);
    } catch (const std::exception&) {
      port_.reset();
      throw;
    }
    if (n == 0) break;
    parser_.feed(
        std::span<const std::uint8_t>(buf.data(), n), [](const CommandFrame&) {},
        [&](const StateFrame& s) {
          RobotMeasurement m;
          m.t_ms = s.time_us * 1e-3;
          m.r = s.r;
          m.w = s.w;
          m.motor = s.motor;
          m.tension = s.tension;
          m.has_tension = s.tension.allFinite();
          // widen the 32-bit sequence next to the newest one sent
          const std::uint64_t high = last_command_sequence_ & ~0xFFFFFFFFull;
          std::uint64_t seq = high | s.command_sequence;
          if (seq > last_command_sequence_ && high > 0) seq -= 0x100000000ull;
          m.command_sequence = s.command_sequence == 0 ? 0 : seq;
          m.command_stamp_ns = m.command_sequence ? stamps_[m.command_sequence % stamps_.size()] : 0;
          out.push_back(m);
        },
        [](const ChunkFrame&) {}, [&](const ReportFrame& r) { take_report(r); });
  }
}

std::unique_ptr<RobotTransport> make_transport(const std::string& robot, const PlantModel& model,
                                               const EmulatedRobotOptions& o, const Vec6& hold) {
  if (robot == "emulated") return std::make_unique<EmulatedTransport>(model, o, hold);
  if (robot.rfind("serial:", 0) == 0 && robot.size() > 7) return std::make_unique<SerialTransport>(robot.substr(7));
  throw std::invalid_argument("--robot must be 'emulated' or 'serial:DEVICE', not '" + robot + "'");
}

}  // namespace eyeplant::bridge
