// The robot streams' topics and QoS (ROS 2 names: rt/ prefix, sensor-data style QoS for the 1 kHz streams).
#pragma once

#include "eyeplant/eyeplant.h"
#include "eyeplant/wire/entity.hpp"

namespace eyeplant::wire {

using MotorCommandMsg = eyeplant_interfaces_msg_dds__MotorCommand_;
using EyeStateMsg = eyeplant_interfaces_msg_dds__EyeState_;
using RobotStatusMsg = eyeplant_interfaces_msg_dds__RobotStatus_;
using RobotControlMsg = eyeplant_interfaces_msg_dds__RobotControl_;
using MotorTrajectoryMsg = eyeplant_interfaces_msg_dds__MotorTrajectory_;
template <>
struct TopicDescriptor<MotorCommandMsg> {
  static constexpr const dds_topic_descriptor_t* value = &eyeplant_interfaces_msg_dds__MotorCommand__desc;
};
template <>
struct TopicDescriptor<EyeStateMsg> {
  static constexpr const dds_topic_descriptor_t* value = &eyeplant_interfaces_msg_dds__EyeState__desc;
};
template <>
struct TopicDescriptor<RobotStatusMsg> {
  static constexpr const dds_topic_descriptor_t* value = &eyeplant_interfaces_msg_dds__RobotStatus__desc;
};
template <>
struct TopicDescriptor<RobotControlMsg> {
  static constexpr const dds_topic_descriptor_t* value = &eyeplant_interfaces_msg_dds__RobotControl__desc;
};
template <>
struct TopicDescriptor<MotorTrajectoryMsg> {
  static constexpr const dds_topic_descriptor_t* value = &eyeplant_interfaces_msg_dds__MotorTrajectory__desc;
};

inline constexpr const char* kMotorCommandTopic = "rt/eyeplant/robot/motor_command";
inline constexpr const char* kEyeStateTopic = "rt/eyeplant/robot/eye_state";
inline constexpr const char* kRobotStatusTopic = "rt/eyeplant/robot/status";
inline constexpr const char* kRobotControlTopic = "rt/eyeplant/robot/control";
inline constexpr const char* kMotorTrajectoryTopic = "rt/eyeplant/robot/trajectory";

// A stalled stream is seen within this many milliseconds (five periods at 1 kHz).
inline constexpr int kStreamDeadlineMs = 5;

// Motor commands and eye state: best effort, keep last 1, volatile, with the stream deadline.
void set_stream_qos(dds_qos_t* q);
// Robot status: reliable, transient-local, keep last 1, with a liveliness lease. Control: reliable, keep all.
void set_robot_status_qos(dds_qos_t* q, int lease_ms);
void set_robot_control_qos(dds_qos_t* q);  // also the trajectories'

struct RobotTopics {
  Topic<MotorCommandMsg> command;
  Topic<EyeStateMsg> state;
  Topic<RobotStatusMsg> status;
  Topic<RobotControlMsg> control;
  Topic<MotorTrajectoryMsg> trajectory;
  explicit RobotTopics(dds_entity_t participant);
};

// Wall-clock time in ns (CLOCK_REALTIME: the stamps of the robot streams).
std::int64_t now_ns();

}  // namespace eyeplant::wire
