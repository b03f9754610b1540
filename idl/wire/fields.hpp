// What the service's and the robot streams' messages share: bounded strings and sequences as Cyclone's idlc lays
// them out (_length, _maximum, _buffer, _release), and the fields both carry (motor angles, a state sample, a
// feedback point) to and from core types.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "eyeplant/eyeplant.h"
#include "eyeplant/linearize/tracking_feedback.hpp"
#include "eyeplant/sim/simulation.hpp"

namespace eyeplant::wire {

using MotorMsg = eyeplant_interfaces_srv_dds__MotorAngles;
using StateMsg = eyeplant_interfaces_srv_dds__StateSample;
using FeedbackMsg = eyeplant_interfaces_srv_dds__FeedbackPoint;

// Copies into a bounded IDL string, truncating; always NUL-terminated.
template <std::size_t N>
void copy_string(char (&dst)[N], const std::string& s) {
  const std::size_t n = std::min(s.size(), N - 1);
  s.copy(dst, n);
  dst[n] = '\0';
}
// A sequence of an outgoing message pointing at `v`, which must outlive the message.
template <class Seq, class T>
void point(Seq& seq, std::vector<T>& v) {
  seq._length = seq._maximum = static_cast<uint32_t>(v.size());
  seq._buffer = v.empty() ? nullptr : v.data();
  seq._release = false;
}

// fn(element) for each element of an incoming message's sequence.
template <class Seq, class Fn>
void each(const Seq& seq, Fn&& fn) {
  for (uint32_t i = 0; i < seq._length; ++i) fn(seq._buffer[i]);
}

// Reads a bounded IDL string that a peer may have left unterminated.
template <std::size_t N>
std::string read_string(const char (&src)[N]) {
  std::size_t n = 0;
  while (n < N && src[n] != '\0') ++n;
  return std::string(src, n);
}

StateMsg state_msg(const Sample& s);
Sample sample_from(const StateMsg& m);
Vec6 motor_from(const MotorMsg& m);
MotorMsg motor_msg(const Vec6& u);
FeedbackMsg feedback_msg(const TrackedState& planned, const TrackingGain& k);
TrackedState feedback_state_from(const FeedbackMsg& m);
TrackingGain feedback_gain_from(const FeedbackMsg& m);

}  // namespace eyeplant::wire
