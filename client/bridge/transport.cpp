#include "bridge/transport.hpp"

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

SerialTransport::SerialTransport(const std::string& device) : device_(device), port_(std::make_unique<SerialPort>(device)) {}

SerialPort& SerialTransport::line() {
  if (!port_) {
    const auto now = std::chrono::steady_clock::now();
    if (now < next_attempt_) throw std::runtime_error("the serial line " + device_ + " is down (reopening it every 0.5 s)");
    next_attempt_ = now + std::chrono::milliseconds(500);
    port_ = std::make_unique<SerialPort>(device_);  // throws while the device is not there
    rejected_before_ += parser_.counters().rejected();
    parser_ = FrameParser();  // a new line starts mid-stream
  }
  return *port_;
}

void SerialTransport::send(const RobotCommand& c) {
  CommandFrame f;
  f.sequence = ++frame_sequence_;
  f.command_sequence = static_cast<std::uint32_t>(c.sequence);
  f.u = c.u;
  stamps_[c.sequence % stamps_.size()] = c.stamp_ns;
  if (c.sequence > last_command_sequence_) last_command_sequence_ = c.sequence;
  FrameBytes bytes;
  const std::size_t n = encode(f, bytes);
  SerialPort& port = line();
  if (!port.write_all(std::span<const std::uint8_t>(bytes.data(), n))) {
    port_.reset();
    throw std::runtime_error("the serial line " + device_ + " takes no more bytes");
  }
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
    parser_.feed(std::span<const std::uint8_t>(buf.data(), n), [](const CommandFrame&) {},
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
                 });
  }
}

std::unique_ptr<RobotTransport> make_transport(const std::string& robot, const PlantModel& model, const EmulatedRobotOptions& o,
                                               const Vec6& hold) {
  if (robot == "emulated") return std::make_unique<EmulatedTransport>(model, o, hold);
  if (robot.rfind("serial:", 0) == 0 && robot.size() > 7) return std::make_unique<SerialTransport>(robot.substr(7));
  throw std::invalid_argument("--robot must be 'emulated' or 'serial:DEVICE', not '" + robot + "'");
}

}  // namespace eyeplant::bridge
