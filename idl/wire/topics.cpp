#include "eyeplant/wire/topics.hpp"

namespace eyeplant::wire {

std::string server_partition(const std::string& server_id) { return "eyeplant." + server_id; }

std::string reply_partition(const std::string& server_id, const dds_guid_t& client) {
  static const char* hex = "0123456789abcdef";
  std::string p = server_partition(server_id) + ".";
  for (unsigned char b : client.v) p += hex[b >> 4], p += hex[b & 15];
  return p;
}

void set_rpc_qos(dds_qos_t* q) {
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
  dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
  dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
}

void set_reply_qos(dds_qos_t* q) {
  set_rpc_qos(q);
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, 0);
}

void set_status_qos(dds_qos_t* q, int lease_ms) {
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
  dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_liveliness(q, DDS_LIVELINESS_AUTOMATIC, DDS_MSECS(lease_ms));
}

void set_ros_service_qos(dds_qos_t* q, const std::string& service_id, bool reply_writer) {
  set_rpc_qos(q);
  if (reply_writer) {
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, 0);
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 16);
  }
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(q, 1, &xcdr1);
  const std::string user_data = "serviceid=" + service_id + ";";
  dds_qset_userdata(q, user_data.data(), user_data.size());
}

namespace {

Entity with_partition(dds_entity_t participant, const std::string& partition, bool publisher) {
  Qos q;
  dds_qset_partition1(q.get(), partition.c_str());
  return publisher
             ? Entity(dds_create_publisher(participant, q.get(), nullptr), "creating a publisher in " + partition)
             : Entity(dds_create_subscriber(participant, q.get(), nullptr), "creating a subscriber in " + partition);
}
}  // namespace

Topics::Topics(dds_entity_t participant)
    : plan_request(participant, kPlanRequestTopic),
      plan_reply(participant, kPlanReplyTopic),
      step_request(participant, kStepRequestTopic),
      step_reply(participant, kStepReplyTopic),
      status(participant, kStatusTopic) {}

Entity make_publisher(dds_entity_t participant, const std::string& partition) {
  return with_partition(participant, partition, true);
}
Entity make_subscriber(dds_entity_t participant, const std::string& partition) {
  return with_partition(participant, partition, false);
}

}  // namespace eyeplant::wire
