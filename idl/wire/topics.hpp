// Topic names and QoS that every eyeplant peer shares (ROS 2 naming where it costs little).
#pragma once

#include <string>

#include "eyeplant/eyeplant.h"
#include "eyeplant/wire/entity.hpp"

namespace eyeplant::wire {

using PlanRequestMsg = eyeplant_interfaces_srv_dds__Plan_Request_;
using PlanReplyMsg = eyeplant_interfaces_srv_dds__Plan_Response_;
using StepRequestMsg = eyeplant_interfaces_srv_dds__Step_Request_;
using StepReplyMsg = eyeplant_interfaces_srv_dds__Step_Response_;
using StatusMsg = eyeplant_interfaces_srv_dds__ServerStatus;
using RosStatusMsg = eyeplant_interfaces_msg_dds__ServerStatus_;
template <>
struct TopicDescriptor<PlanRequestMsg> {
  static constexpr const dds_topic_descriptor_t* value = &eyeplant_interfaces_srv_dds__Plan_Request__desc;
};
template <>
struct TopicDescriptor<PlanReplyMsg> {
  static constexpr const dds_topic_descriptor_t* value = &eyeplant_interfaces_srv_dds__Plan_Response__desc;
};
template <>
struct TopicDescriptor<StepRequestMsg> {
  static constexpr const dds_topic_descriptor_t* value = &eyeplant_interfaces_srv_dds__Step_Request__desc;
};
template <>
struct TopicDescriptor<StepReplyMsg> {
  static constexpr const dds_topic_descriptor_t* value = &eyeplant_interfaces_srv_dds__Step_Response__desc;
};
template <>
struct TopicDescriptor<StatusMsg> {
  static constexpr const dds_topic_descriptor_t* value = &eyeplant_interfaces_srv_dds__ServerStatus_desc;
};
template <>
struct TopicDescriptor<RosStatusMsg> {
  static constexpr const dds_topic_descriptor_t* value = &eyeplant_interfaces_msg_dds__ServerStatus__desc;
};

inline constexpr const char* kPlanRequestTopic = "rq/eyeplant/planRequest";
inline constexpr const char* kPlanReplyTopic = "rr/eyeplant/planReply";
inline constexpr const char* kStepRequestTopic = "rq/eyeplant/stepRequest";
inline constexpr const char* kStepReplyTopic = "rr/eyeplant/stepReply";
inline constexpr const char* kStatusTopic = "rt/eyeplant/server_status";
inline constexpr const char* kRosStatusTopic = "rt/eyeplant/status";  // `--ros2`: the status as ROS 2 reads it
inline constexpr dds_domainid_t kDefaultDomain = 42;

// The partition in which a server takes its requests.
std::string server_partition(const std::string& server_id);
// The partition in which a server writes the replies to one client, named by the client's participant GUID: each
// client has reply writers of its own, so that a client that stops reading holds back no other client's replies.
std::string reply_partition(const std::string& server_id, const dds_guid_t& client);

// Requests and replies: reliable, keep all (a burst into a shallow keep-last history would be lost silently).
void set_rpc_qos(dds_qos_t* q);
// A server's reply writers: as set_rpc_qos, but a write into a full history returns at once (DDS_RETCODE_TIMEOUT)
// instead of blocking the worker: the reply waits aside and is written again later.
void set_reply_qos(dds_qos_t* q);
// Server status: reliable, transient-local, keep last 1 per server, with a liveliness lease.
void set_status_qos(dds_qos_t* q, int lease_ms);
// What faces ROS 2 (`--ros2`, rmw_cyclonedds' services): the default partition, XCDR1, and user data
// "serviceid=ID;" on the request readers and reply writers, by which a ROS 2 client sees the service available.
// Its reply writers keep the last 16 replies (as ROS 2's services profile keeps 10) and so never block: every ROS 2
// client reads them and takes its own by the header's client id, and one that falls behind only loses its own.
void set_ros_service_qos(dds_qos_t* q, const std::string& service_id, bool reply_writer);

struct Topics {
  Topic<PlanRequestMsg> plan_request;
  Topic<PlanReplyMsg> plan_reply;
  Topic<StepRequestMsg> step_request;
  Topic<StepReplyMsg> step_reply;
  Topic<StatusMsg> status;
  explicit Topics(dds_entity_t participant);
};

// A publisher or subscriber bound to one partition.
Entity make_publisher(dds_entity_t participant, const std::string& partition);
Entity make_subscriber(dds_entity_t participant, const std::string& partition);

}  // namespace eyeplant::wire
