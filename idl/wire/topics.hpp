// Topic names and QoS that every eyeplant peer shares (ROS 2 naming where it costs little).
#pragma once

#include <string>

#include "eyeplant.h"
#include "wire/entity.hpp"

namespace eyeplant::wire {

using PlanRequestMsg = eyeplant_srv_dds__Plan_Request_;
using PlanReplyMsg = eyeplant_srv_dds__Plan_Response_;
using StepRequestMsg = eyeplant_srv_dds__Step_Request_;
using StepReplyMsg = eyeplant_srv_dds__Step_Response_;
using StatusMsg = eyeplant_srv_dds__ServerStatus;

inline constexpr const char* kPlanRequestTopic = "rq/eyeplant/planRequest";
inline constexpr const char* kPlanReplyTopic = "rr/eyeplant/planReply";
inline constexpr const char* kStepRequestTopic = "rq/eyeplant/stepRequest";
inline constexpr const char* kStepReplyTopic = "rr/eyeplant/stepReply";
inline constexpr const char* kStatusTopic = "rt/eyeplant/server_status";
inline constexpr dds_domainid_t kDefaultDomain = 42;

// The partition in which a server takes its requests and writes its replies.
std::string server_partition(const std::string& server_id);

// Requests and replies: reliable, keep all (a burst into a shallow keep-last history would be lost silently).
void set_rpc_qos(dds_qos_t* q);
// Server status: reliable, transient-local, keep last 1 per server, with a liveliness lease.
void set_status_qos(dds_qos_t* q, int lease_ms);

struct Topics {
  Entity plan_request, plan_reply, step_request, step_reply, status;
  explicit Topics(dds_entity_t participant);
};

// A publisher or subscriber bound to one partition.
Entity make_publisher(dds_entity_t participant, const std::string& partition);
Entity make_subscriber(dds_entity_t participant, const std::string& partition);

}  // namespace eyeplant::wire
