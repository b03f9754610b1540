// Wire messages to and from core types. Outgoing messages own the storage their sequences point at.
#pragma once

#include <string>
#include <vector>

#include "planners/planner.hpp"
#include "wire/topics.hpp"

namespace eyeplant::wire {

using Header = eyeplant_srv_dds__RequestHeader;
using MotorMsg = eyeplant_srv_dds__MotorCommand;
using StateMsg = eyeplant_srv_dds__StateSample;

// Copies into a bounded IDL string, truncating; always NUL-terminated.
template <std::size_t N>
void copy_string(char (&dst)[N], const std::string& s) {
  const std::size_t n = std::min(s.size(), N - 1);
  s.copy(dst, n);
  dst[n] = '\0';
}
// Reads a bounded IDL string that a peer may have left unterminated.
template <std::size_t N>
std::string read_string(const char (&src)[N]) {
  std::size_t n = 0;
  while (n < N && src[n] != '\0') ++n;
  return std::string(src, n);
}

struct PlanRequestOut {
  PlanRequestMsg msg{};
  std::vector<int32_t> durations;
};
PlanRequestOut plan_request_msg(const PlanRequest& r, const std::string& planner, const Header& h);
PlanRequest plan_request_from(const PlanRequestMsg& m);

struct PlanReplyOut {
  PlanReplyMsg msg{};
  std::vector<MotorMsg> commands;
  std::vector<StateMsg> trajectory;
};
PlanReplyOut plan_reply_msg(const PlanResult& r, const Header& h, const std::string& server_id);
PlanReplyOut plan_error_msg(const Header& h, int32_t status, const std::string& message, const std::string& server_id);
// The client's view of a reply: the result as a local plan would have returned it (without the sweep).
PlanResult plan_result_from(const PlanReplyMsg& m);

int32_t status_code(PlanStatus s);
PlanStatus plan_status_from(int32_t code);

StateMsg state_msg(const Sample& s);
Sample sample_from(const StateMsg& m);
Vec6 motor_from(const MotorMsg& m);
MotorMsg motor_msg(const Vec6& u);

}  // namespace eyeplant::wire
