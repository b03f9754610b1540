#include "eyeplant/wire/robot_topics.hpp"

#include <time.h>

namespace eyeplant::wire {

void set_stream_qos(dds_qos_t* q) {
  dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
  dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
  dds_qset_deadline(q, DDS_MSECS(kStreamDeadlineMs));
}

void set_robot_status_qos(dds_qos_t* q, int lease_ms) {
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
  dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_liveliness(q, DDS_LIVELINESS_AUTOMATIC, DDS_MSECS(lease_ms));
}

void set_robot_control_qos(dds_qos_t* q) {
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
  dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
}

RobotTopics::RobotTopics(dds_entity_t participant)
    : command(participant, kMotorCommandTopic),
      state(participant, kEyeStateTopic),
      status(participant, kRobotStatusTopic),
      control(participant, kRobotControlTopic),
      trajectory(participant, kMotorTrajectoryTopic) {}

std::int64_t now_ns() {
  timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

}  // namespace eyeplant::wire
