// The service's messages (plan, step, server status) to and from core types: every request and reply is
// assembled and read here, and nowhere else. Outgoing messages own the storage their sequences point at (they
// can be moved, not copied); an outgoing message that would break a bound of the IDL is refused with a sentence
// that names the bound, before anything is written.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "eyeplant/execution/saccade.hpp"
#include "eyeplant/linearize/tracking_feedback.hpp"
#include "eyeplant/wire/fields.hpp"
#include "eyeplant/wire/service/status.hpp"
#include "eyeplant/wire/topics.hpp"

namespace eyeplant::wire {

using Header = eyeplant_interfaces_srv_dds__RequestHeader;
using NamedMsg = eyeplant_interfaces_srv_dds__NamedValue;
using DurationCostMsg = eyeplant_interfaces_srv_dds__DurationCost;

// The IDL's bounds (idl/eyeplant.idl), so that a peer hears which one a request breaks.
inline constexpr std::size_t kMaxDurations = 64;
inline constexpr std::size_t kMaxWeights = 16;
inline constexpr std::size_t kMaxStepCommands = 10000;
inline constexpr std::size_t kMaxPlanCommands = 4096;
inline constexpr std::size_t kMaxSweep = 64;
inline constexpr std::size_t kMaxPlantConfig =
    sizeof(PlanRequestMsg::plant) - 1;  // characters of a plant configuration
inline constexpr std::size_t kMaxPlantsHeld = 16;

// --- plan ---
struct PlanCall {
  Header header{};
  std::string planner;
  PlanRequest request;
  std::string plant;    // a whole plant configuration (JSON); empty: the server's own
  std::string refusal;  // set when the message cannot be a request (an unknown cost term): answered invalid_request
};
struct PlanRequestOut {
  PlanRequestMsg msg{};
  std::vector<int32_t> durations;
  std::vector<NamedMsg> weights;
  PlanRequestOut() = default;
  PlanRequestOut(PlanRequestOut&&) = default;
  PlanRequestOut(const PlanRequestOut&) = delete;
};
// Throws std::invalid_argument when the request breaks a bound of the IDL (which one, and its limit).
PlanRequestOut plan_request_msg(const PlanCall& call);
PlanCall plan_call_from(const PlanRequestMsg& m);

// A reply as the client sees it: the saccade as a local plan_and_execute would have returned it.
struct PlanAnswer {
  Header header{};
  ReplyStatus status = ReplyStatus::Ok;
  std::string server_id;
  Saccade saccade;
};
struct PlanReplyOut {
  PlanReplyMsg msg{};
  std::vector<NamedMsg> weights, costs;
  std::vector<std::vector<NamedMsg>> sweep_terms;
  std::vector<DurationCostMsg> sweep;
  std::vector<MotorMsg> commands;
  std::vector<StateMsg> trajectory;
  std::vector<FeedbackMsg> gains;
  PlanReplyOut() = default;
  PlanReplyOut(PlanReplyOut&&) = default;
  PlanReplyOut& operator=(PlanReplyOut&&) = default;
  PlanReplyOut(const PlanReplyOut&) = delete;
};
PlanReplyOut plan_reply_msg(const Header& h, const Saccade& s, const std::string& server_id);
PlanReplyOut plan_error_msg(const Header& h, ReplyStatus status, const std::string& message,
                            const std::string& server_id);
PlanAnswer plan_answer_from(const PlanReplyMsg& m);

// --- step ---
struct StepCall {
  Header header{};
  std::uint64_t session = 0;  // 0 opens a new session at rest at `initial`
  bool surrogate = false;
  Vec3 initial = Vec3::Zero();
  std::vector<Vec6> commands;
  std::string plant;                         // a new session's plant configuration (JSON); empty: the server's own
  std::uint64_t noise_seed = 1;              // a new session's draw of the motor noise
  std::vector<TrackingPoint> feedback = {};  // empty: open loop; else one per command (tracking_feedback.hpp)
};
struct StepRequestOut {
  StepRequestMsg msg{};
  std::vector<MotorMsg> commands;
  std::vector<FeedbackMsg> feedback;
  StepRequestOut() = default;
  StepRequestOut(StepRequestOut&&) = default;
  StepRequestOut(const StepRequestOut&) = delete;
};
// Throws std::invalid_argument beyond kMaxStepCommands commands (or feedback points).
StepRequestOut step_request_msg(const StepCall& call);
StepCall step_call_from(const StepRequestMsg& m);

struct StepAnswer {
  Header header{};
  ReplyStatus status = ReplyStatus::Ok;
  std::string message, server_id;
  std::uint64_t session = 0;
  bool surrogate = false;
  std::vector<Sample> states;  // the session's state before the first command, then after each
  std::uint32_t feedback_steps = 0, feedback_clips = 0;  // commands corrected by the feedback, and of those clipped
};
struct StepReplyOut {
  StepReplyMsg msg{};
  std::vector<StateMsg> states;
  StepReplyOut() = default;
  StepReplyOut(StepReplyOut&&) = default;
  StepReplyOut& operator=(StepReplyOut&&) = default;
  StepReplyOut(const StepReplyOut&) = delete;
};
StepReplyOut step_reply_msg(const StepAnswer& a);
StepAnswer step_answer_from(const StepReplyMsg& m);

// --- server status ---
struct PlantHeld {
  std::string plant_hash;
  double surrogate = -1.0;  // 1 loaded, 0..1 training, -1 not loaded
};
struct ServerInfo {
  std::string id, version, partition, plant_hash, surrogate_hash, capabilities;
  int32_t workers = 0, queued = 0, in_flight = 0;
  std::uint64_t served = 0, sessions = 0;
  std::uint32_t clients = 0;
  std::vector<PlantHeld> plants;
};
// The keyed status (srv::dds_::ServerStatus) or ROS 2's unkeyed one (msg::dds_::ServerStatus_): the same fields.
template <class Msg>
struct StatusOf {
  Msg msg{};
  std::vector<eyeplant_interfaces_srv_dds__PlantHeld> plants;
  StatusOf() = default;
  StatusOf(StatusOf&&) = default;
  StatusOf& operator=(StatusOf&&) = default;
  StatusOf(const StatusOf&) = delete;
};
using StatusOut = StatusOf<StatusMsg>;
using RosStatusOut = StatusOf<RosStatusMsg>;
StatusOut status_msg(const ServerInfo& s);
RosStatusOut ros_status_msg(const ServerInfo& s);
ServerInfo server_info_from(const StatusMsg& m);

}  // namespace eyeplant::wire
