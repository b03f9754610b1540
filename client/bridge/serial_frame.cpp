#include "bridge/serial_frame.hpp"

#include <cstring>

namespace eyeplant::bridge {

std::uint16_t crc16_ccitt(std::span<const std::uint8_t> bytes) {
  std::uint16_t crc = 0xFFFF;
  for (std::uint8_t b : bytes) {
    crc = static_cast<std::uint16_t>(crc ^ (b << 8));
    for (int k = 0; k < 8; ++k) crc = static_cast<std::uint16_t>(crc & 0x8000 ? (crc << 1) ^ 0x1021 : crc << 1);
  }
  return crc;
}

namespace {
void put_u32(std::uint8_t* p, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) p[k] = static_cast<std::uint8_t>(v >> (8 * k));
}
void put_u16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
std::uint16_t get_u16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }
std::uint32_t get_u32(const std::uint8_t* p) {
  std::uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v |= static_cast<std::uint32_t>(p[k]) << (8 * k);
  return v;
}
void put_f32(std::uint8_t* p, double x) {
  const float f = static_cast<float>(x);
  std::uint32_t bits;
  std::memcpy(&bits, &f, 4);
  put_u32(p, bits);
}
double get_f32(const std::uint8_t* p) {
  const std::uint32_t bits = get_u32(p);
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

// Header and CRC around a payload already written at out[8..8+payload).
std::size_t seal(FrameBytes& out, std::uint8_t type, std::uint32_t sequence, std::size_t payload) {
  out[0] = kSync0;
  out[1] = kSync1;
  out[2] = static_cast<std::uint8_t>(5 + payload);
  out[3] = type;
  put_u32(&out[4], sequence);
  const std::size_t end = 8 + payload;
  const std::uint16_t crc = crc16_ccitt(std::span<const std::uint8_t>(&out[2], end - 2));
  out[end] = static_cast<std::uint8_t>(crc & 0xFF);
  out[end + 1] = static_cast<std::uint8_t>(crc >> 8);
  return end + 2;
}

template <class V>
std::uint8_t* put_vec(std::uint8_t* p, const V& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i, p += 4) put_f32(p, v(i));
  return p;
}
template <class V>
const std::uint8_t* get_vec(const std::uint8_t* p, V& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i, p += 4) v(i) = get_f32(p);
  return p;
}
}  // namespace

std::size_t encode(const CommandFrame& f, FrameBytes& out) {
  put_u32(&out[8], f.command_sequence);
  put_vec(&out[12], f.u);
  return seal(out, kCommandFrame, f.sequence, kCommandPayload);
}

std::size_t encode(const StateFrame& f, FrameBytes& out) {
  std::uint8_t* p = &out[8];
  put_u32(p, f.command_sequence);
  put_u32(p + 4, f.time_us);
  p = put_vec(p + 8, f.r);
  p = put_vec(p, f.w);
  p = put_vec(p, f.motor);
  put_vec(p, f.tension);
  return seal(out, kStateFrame, f.sequence, kStatePayload);
}

std::size_t encode(const ChunkFrame& f, FrameBytes& out) {
  std::uint8_t* p = &out[8];
  put_u32(p, f.id);
  put_u32(p + 4, f.first_sequence);
  put_u32(p + 8, f.total);
  put_u16(p + 12, f.lead);
  put_u32(p + 14, f.first_point);
  p[18] = f.n;
  p += kChunkHeader;
  for (std::size_t k = 0; k < f.n; ++k) p = put_vec(p, f.u[k]);
  return seal(out, kChunkFrame, f.sequence, kChunkHeader + 24 * std::size_t{f.n});
}

std::size_t encode(const ReportFrame& f, FrameBytes& out) {
  std::uint8_t* p = &out[8];
  put_u32(p, f.id);
  put_u32(p + 4, f.received);
  put_u32(p + 8, f.played);
  put_u32(p + 12, f.underruns);
  p[16] = f.state;
  return seal(out, kReportFrame, f.sequence, kReportPayload);
}

void FrameParser::drop(std::size_t n) {
  std::memmove(buf_.data(), buf_.data() + n, len_ - n);
  len_ -= n;
}

int FrameParser::try_frame() {
  if (buf_[0] != kSync0 || (len_ >= 2 && buf_[1] != kSync1)) {
    ++counters_.skipped_bytes;
    drop(1);
    return -1;
  }
  if (len_ < 4) return 0;
  const std::size_t length = buf_[2];
  const std::uint8_t type = buf_[3];
  const bool chunk = type == kChunkFrame && length > 5 + kChunkHeader && (length - 5 - kChunkHeader) % 24 == 0 &&
                     (length - 5 - kChunkHeader) / 24 <= kChunkPoints;
  const bool fits = (type == kCommandFrame && length == 5 + kCommandPayload) ||
                    (type == kStateFrame && length == 5 + kStatePayload) ||
                    (type == kReportFrame && length == 5 + kReportPayload) || chunk;
  if (!fits) {
    ++counters_.bad_length;
    drop(1);  // resume the scan right after this sync
    return -1;
  }
  const std::size_t total = 3 + length + 2;
  if (len_ < total) return 0;
  const std::uint16_t crc = crc16_ccitt(std::span<const std::uint8_t>(&buf_[2], 1 + length));
  if (crc != (buf_[3 + length] | (buf_[4 + length] << 8))) {
    ++counters_.bad_crc;
    drop(1);
    return -1;
  }
  const std::uint32_t sequence = get_u32(&buf_[4]);
  const std::uint8_t* p = &buf_[8];
  if (type == kCommandFrame) {
    cmd_.sequence = sequence;
    cmd_.command_sequence = get_u32(p);
    get_vec(p + 4, cmd_.u);
  } else if (type == kStateFrame) {
    state_.sequence = sequence;
    state_.command_sequence = get_u32(p);
    state_.time_us = get_u32(p + 4);
    p = get_vec(p + 8, state_.r);
    p = get_vec(p, state_.w);
    p = get_vec(p, state_.motor);
    get_vec(p, state_.tension);
  } else if (type == kChunkFrame) {
    chunk_.sequence = sequence;
    chunk_.id = get_u32(p);
    chunk_.first_sequence = get_u32(p + 4);
    chunk_.total = get_u32(p + 8);
    chunk_.lead = get_u16(p + 12);
    chunk_.first_point = get_u32(p + 14);
    chunk_.n = static_cast<std::uint8_t>((length - 5 - kChunkHeader) / 24);  // what the length holds (the byte agrees)
    if (p[18] != chunk_.n) {
      ++counters_.bad_length;
      drop(1);
      return -1;
    }
    p += kChunkHeader;
    for (std::size_t k = 0; k < chunk_.n; ++k) p = get_vec(p, chunk_.u[k]);
  } else {
    report_.sequence = sequence;
    report_.id = get_u32(p);
    report_.received = get_u32(p + 4);
    report_.played = get_u32(p + 8);
    report_.underruns = get_u32(p + 12);
    report_.state = p[16] <= ReportFrame::Aborted ? static_cast<ReportFrame::State>(p[16]) : ReportFrame::None;
  }
  decoded_ = type;
  ++counters_.frames;
  drop(total);
  return 1;
}

}  // namespace eyeplant::bridge
