// The binary framing on the serial line between the bridge and the robot's motor firmware.
//
//   offset  size  field
//   0       2     sync 0xA5 0x5A
//   2       1     length L: the bytes of type, sequence and payload (5 + payload)
//   3       1     type: 0x01 motor command, 0x03 trajectory chunk (bridge -> robot); 0x02 eye state, 0x04 trajectory
//                 report (robot -> bridge)
//   4       4     frame sequence number, uint32, +1 per frame from each side (gaps: lost frames)
//   8       L-5   payload
//   3+L     2     CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection) over bytes 2 .. 2+L
//
// Every multi-byte field is little-endian; reals are IEEE-754 binary32.
//   motor command payload (28 bytes): command stream sequence (uint32, 0 for the hold), u[6] rad, order
//                                     IR MR SR LR IO SO
//   eye state payload (80 bytes): command stream sequence applied (uint32), robot time (uint32, us), r[3] half-rad,
//                                 w[3] rad/s, motor[6] rad, tension[6] N (NaN where not measured)
//   trajectory chunk payload (19 + 24 n bytes, n = 1..8): trajectory id (uint32), the command stream sequence of its
//                                 point 0 (uint32), its points in all (uint32), lead (uint16: periods from the robot's
//                                 receipt of point 0 to its playing it), this chunk's first point (uint32), n (uint8),
//                                 n x u[6] rad
//   trajectory report payload (17 bytes): trajectory id (uint32), points received in order (uint32), points played
//                                 (uint32), underruns (uint32), state (uint8, TrajectoryReport::State)
// Trajectories (021): the bridge sends a checked trajectory ahead in chunks, as many as the robot's buffer of
// kTrajectoryBuffer points has room for by its reports, and sends no motor commands while it plays; the robot plays
// one point per period of its own clock, `lead` periods after point 0 came, and reports each period. A chunk that
// does not continue its trajectory in order is dropped (the report's "received" tells the bridge where to resume);
// a chunk of another id starts that trajectory; a motor command aborts the one playing (an emergency stop, a hold, or
// the stream taking over come as motor commands). A period whose point has not arrived is an underrun: the robot holds
// the last point and plays the next when it comes. In a state frame, the command sequence of a point is its
// trajectory's sequence of point 0 plus its index.
// A receiver scans for the sync; a frame whose length does not fit its type or whose CRC fails is rejected
// and the scan resumes at the byte after that sync, so a truncated frame costs only itself.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "eyeplant/common/types.hpp"

namespace eyeplant::bridge {

inline constexpr std::uint8_t kSync0 = 0xA5, kSync1 = 0x5A;
inline constexpr std::uint8_t kCommandFrame = 0x01, kStateFrame = 0x02, kChunkFrame = 0x03, kReportFrame = 0x04;
inline constexpr std::size_t kCommandPayload = 28, kStatePayload = 80, kReportPayload = 17;
inline constexpr std::size_t kChunkPoints = 8, kChunkHeader = 19;
inline constexpr std::size_t kTrajectoryBuffer = 1024;  // points a robot buffers
inline constexpr std::size_t kMaxFrame = 2 + 1 + 5 + kChunkHeader + 24 * kChunkPoints + 2;

std::uint16_t crc16_ccitt(std::span<const std::uint8_t> bytes);

struct CommandFrame {
  std::uint32_t sequence = 0;
  std::uint32_t command_sequence = 0;
  Vec6 u = Vec6::Zero();
};

struct StateFrame {
  std::uint32_t sequence = 0;
  std::uint32_t command_sequence = 0;
  std::uint32_t time_us = 0;
  Vec3 r = Vec3::Zero(), w = Vec3::Zero();
  Vec6 motor = Vec6::Zero(), tension = Vec6::Zero();
};

struct ChunkFrame {
  std::uint32_t sequence = 0;
  std::uint32_t id = 0, first_sequence = 0, total = 0, first_point = 0;
  std::uint16_t lead = 0;
  std::uint8_t n = 0;
  std::array<Vec6, kChunkPoints> u{};
};

struct ReportFrame {
  enum State : std::uint8_t { None = 0, Waiting = 1, Playing = 2, Done = 3, Aborted = 4 };
  std::uint32_t sequence = 0;
  std::uint32_t id = 0, received = 0, played = 0, underruns = 0;
  State state = None;
};

using FrameBytes = std::array<std::uint8_t, kMaxFrame>;

// Encodes into `out`; returns the frame's length.
std::size_t encode(const CommandFrame& f, FrameBytes& out);
std::size_t encode(const StateFrame& f, FrameBytes& out);
std::size_t encode(const ChunkFrame& f, FrameBytes& out);  // n must be 1..kChunkPoints
std::size_t encode(const ReportFrame& f, FrameBytes& out);

struct ParserCounters {
  std::uint64_t frames = 0;  // accepted
  std::uint64_t bad_crc = 0;
  std::uint64_t bad_length = 0;     // a length that does not fit the type, or an unknown type
  std::uint64_t skipped_bytes = 0;  // bytes outside any frame
  std::uint64_t rejected() const { return bad_crc + bad_length; }
};

// Reassembles frames from a byte stream fed in pieces of any size; no allocation after construction.
class FrameParser {
 public:
  // Feeds bytes; calls on_command, on_state, on_chunk or on_report for each whole, valid frame of its type.
  template <class OnCommand, class OnState, class OnChunk, class OnReport>
  void feed(std::span<const std::uint8_t> bytes, OnCommand&& on_command, OnState&& on_state, OnChunk&& on_chunk,
            OnReport&& on_report);
  template <class OnCommand, class OnState>
  void feed(std::span<const std::uint8_t> bytes, OnCommand&& on_command, OnState&& on_state) {
    feed(
        bytes, on_command, on_state, [](const ChunkFrame&) {}, [](const ReportFrame&) {});
  }
  const ParserCounters& counters() const { return counters_; }

 private:
  // Examines the buffer from its start: 1 = a frame was decoded into cmd_ or state_ (its type in decoded_) and
  // taken off, -1 = bytes were dropped (no frame starts there, or a rejected one did), 0 = needs more bytes.
  int try_frame();
  void drop(std::size_t n);

  std::array<std::uint8_t, 4 * kMaxFrame> buf_{};
  std::size_t len_ = 0;
  std::uint8_t decoded_ = 0;
  CommandFrame cmd_;
  StateFrame state_;
  ChunkFrame chunk_;
  ReportFrame report_;
  ParserCounters counters_;
};

template <class OnCommand, class OnState, class OnChunk, class OnReport>
void FrameParser::feed(std::span<const std::uint8_t> bytes, OnCommand&& on_command, OnState&& on_state,
                       OnChunk&& on_chunk, OnReport&& on_report) {
  // the buffer holds more than the longest frame, so a full buffer always decides its first frame
  for (std::size_t i = 0;;) {
    const std::size_t n = std::min(bytes.size() - i, buf_.size() - len_);
    std::copy_n(bytes.data() + i, n, buf_.data() + len_);
    len_ += n;
    i += n;
    for (int r; len_ > 0 && (r = try_frame()) != 0;) {
      if (r < 0) continue;
      if (decoded_ == kCommandFrame)
        on_command(static_cast<const CommandFrame&>(cmd_));
      else if (decoded_ == kStateFrame)
        on_state(static_cast<const StateFrame&>(state_));
      else if (decoded_ == kChunkFrame)
        on_chunk(static_cast<const ChunkFrame&>(chunk_));
      else
        on_report(static_cast<const ReportFrame&>(report_));
    }
    if (i == bytes.size()) break;
  }
}

}  // namespace eyeplant::bridge
