// What a ROS 2 node on rmw_cyclonedds sees of eyeplant: `eyeplant-server --ros2` answers /eyeplant/plan and
// /eyeplant/step as a ROS 2 service (its request readers and reply writers in the default partition, advertising a
// serviceid as rmw_cyclonedds' availability check looks for), echoing the request header by which each client takes
// its own replies, and publishes /eyeplant/status; the robot bridge's streams read as /eyeplant/robot/* topics; a
// server without --ros2 answers nothing there. The types are the ones rmw_cyclonedds generates from the package.
#include <dds/dds.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <deque>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <thread>

#include "eyeplant_interfaces_rmw.h"
#include "process.hpp"

using namespace std::chrono_literals;
using eyeplant::test::eventually;
using eyeplant::test::Process;

namespace {
using PlanRequest = eyeplant_interfaces_srv_dds__Plan_Request_;
using PlanResponse = eyeplant_interfaces_srv_dds__Plan_Response_;
using StepRequest = eyeplant_interfaces_srv_dds__Step_Request_;
using StepResponse = eyeplant_interfaces_srv_dds__Step_Response_;
using Angles = eyeplant_interfaces_msg_dds__MotorAngles_;

// A domain on the loopback configuration and a participant in it (as rmw_cyclonedds: the default partition).
class Node {
 public:
  explicit Node(int domain) {
    std::ifstream in(EYEPLANT_DDS_CONFIG);
    std::stringstream xml;
    xml << in.rdbuf();
    domain_ = dds_create_domain(static_cast<dds_domainid_t>(domain), xml.str().c_str());
    participant_ = dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
    EXPECT_GT(participant_, 0);
  }
  ~Node() { dds_delete(domain_); }
  // rmw_cyclonedds' own serializer gives Cyclone no XTypes type information (ROS 2's type hash goes in the user
  // data), so that its endpoints match by topic and type name alone: the generated type, without that information.
  dds_entity_t topic(const dds_topic_descriptor_t* d, const char* name) {
    const dds_topic_descriptor_t& plain =
        types_.emplace_back(dds_topic_descriptor_t{d->m_size,
                                                   d->m_align,
                                                   d->m_flagset & ~DDS_TOPIC_XTYPES_METADATA,
                                                   d->m_nkeys,
                                                   d->m_typename,
                                                   d->m_keys,
                                                   d->m_nops,
                                                   d->m_ops,
                                                   d->m_meta,
                                                   {nullptr, 0},
                                                   {nullptr, 0},
                                                   d->restrict_data_representation});
    const dds_entity_t t = dds_create_topic(participant_, &plain, name, nullptr, nullptr);
    EXPECT_GT(t, 0) << name << ": " << dds_strretcode(t);
    return t;
  }
  dds_entity_t get() const { return participant_; }

 private:
  dds_entity_t domain_ = 0, participant_ = 0;
  std::deque<dds_topic_descriptor_t> types_;
};

// rmw_cyclonedds' services profile: reliable, volatile, keep last 10, XCDR1; its client's ids in the user data.
dds_qos_t* service_qos() {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 10);
  dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(q, 1, &xcdr1);
  const char user_data[] = "clientid=01.0f.aa.bb.cc.dd.ee.ff.00.11.22.33.44.55.66.77;";
  dds_qset_userdata(q, user_data, sizeof user_data - 1);
  return q;
}

// The serviceid in an endpoint's user data ("serviceid=...;"), or "".
std::string service_id(const dds_qos_t* qos) {
  void* data = nullptr;
  size_t size = 0;
  if (!dds_qget_userdata(qos, &data, &size) || !data) return "";
  const std::string text(static_cast<const char*>(data), size);
  dds_free(data);
  const std::size_t at = text.find("serviceid=");
  if (at == std::string::npos) return "";
  return text.substr(at + 10, text.find(';', at) - at - 10);
}

// rmw_service_server_is_available: a matched request reader and a matched reply writer with the same serviceid.
bool service_available(dds_entity_t request_writer, dds_entity_t reply_reader) {
  std::set<std::string> readers;
  dds_instance_handle_t hs[16];
  const dds_return_t nr = dds_get_matched_subscriptions(request_writer, hs, 16);
  for (dds_return_t i = 0; i < nr; ++i)
    if (dds_builtintopic_endpoint_t* e = dds_get_matched_subscription_data(request_writer, hs[i])) {
      readers.insert(service_id(e->qos));
      dds_builtintopic_free_endpoint(e);
    }
  const dds_return_t nw = dds_get_matched_publications(reply_reader, hs, 16);
  for (dds_return_t i = 0; i < nw; ++i)
    if (dds_builtintopic_endpoint_t* e = dds_get_matched_publication_data(reply_reader, hs[i])) {
      const std::string id = service_id(e->qos);
      dds_builtintopic_free_endpoint(e);
      if (!id.empty() && readers.count(id)) return true;
    }
  return false;
}

// A ROS 2 service client of one service, as rmw_cyclonedds makes it.
template <class Request, class Response>
class ServiceClient {
 public:
  ServiceClient(Node& node, const dds_topic_descriptor_t* req_type, const dds_topic_descriptor_t* rep_type,
                const char* name) {
    dds_qos_t* q = service_qos();
    writer_ = dds_create_writer(node.get(), node.topic(req_type, (std::string("rq/") + name + "Request").c_str()), q,
                                nullptr);
    reader_ =
        dds_create_reader(node.get(), node.topic(rep_type, (std::string("rr/") + name + "Reply").c_str()), q, nullptr);
    dds_delete_qos(q);
    EXPECT_GT(writer_, 0);
    EXPECT_GT(reader_, 0);
    dds_get_instance_handle(writer_, &guid_);  // rmw_cyclonedds' request header guid: the request writer's handle
  }
  std::string matches() const {
    dds_instance_handle_t hs[16];
    return "; matched readers " + std::to_string(dds_get_matched_subscriptions(writer_, hs, 16)) + ", writers " +
           std::to_string(dds_get_matched_publications(reader_, hs, 16));
  }
  bool available(std::chrono::milliseconds timeout) const {
    return eventually([&] { return service_available(writer_, reader_); }, timeout);
  }
  // Sends `r` with the next sequence number and waits for the reply that carries this client's guid and it.
  template <class Fn>
  bool call(Request& r, std::chrono::milliseconds timeout, Fn&& check) {
    r.guid = guid_;
    r.seq = ++seq_;
    EXPECT_EQ(dds_write(writer_, &r), DDS_RETCODE_OK);
    bool got = false;
    eventually(
        [&] {
          void* samples[1] = {nullptr};
          dds_sample_info_t info;
          while (!got && dds_take(reader_, samples, &info, 1, 1) == 1) {
            const auto* m = static_cast<const Response*>(samples[0]);
            if (info.valid_data && m->guid == guid_ && m->seq == seq_) {  // rmw_take_response's filter
              check(*m);
              got = true;
            }
            dds_return_loan(reader_, samples, 1);
          }
          return got;
        },
        timeout);
    return got;
  }

 private:
  dds_entity_t writer_ = 0, reader_ = 0;
  dds_instance_handle_t guid_ = 0;
  int64_t seq_ = 0;
};

// /eyeplant/plan's client.
struct PlanClient : ServiceClient<PlanRequest, PlanResponse> {
  explicit PlanClient(Node& node)
      : ServiceClient(node, &eyeplant_interfaces_srv_dds__Plan_Request__desc,
                      &eyeplant_interfaces_srv_dds__Plan_Response__desc, "eyeplant/plan") {}
};

template <std::size_t N>
void set(char (&dst)[N], const char* s) {
  std::strncpy(dst, s, N - 1);
  dst[N - 1] = 0;
}

// The server, started with the test surrogate; returns when it says it is ready.
std::unique_ptr<Process> server(int domain, bool ros2, const std::string& name) {
  const std::string dir = eyeplant::test::test_dir(name);
  std::vector<std::string> argv = {EYEPLANT_SERVER_BIN,
                                   "--domain",
                                   std::to_string(domain),
                                   "--dds-config",
                                   EYEPLANT_DDS_CONFIG,
                                   "--surrogate",
                                   EYEPLANT_TEST_SURROGATE,
                                   "--id",
                                   name,
                                   "--workers",
                                   "1"};
  if (ros2) argv.push_back("--ros2");
  auto p = std::make_unique<Process>(argv, dir + "/server.log");
  EXPECT_TRUE(eventually([&] { return p->output().find("ready in domain") != std::string::npos; }, 60s)) << p->output();
  return p;
}
}  // namespace

TEST(Ros2, AServiceClientIsAnsweredAndTheStatusPublished) {
  const int domain = 175;
  auto srv = server(domain, true, "ros2srv");
  Node node(domain);
  PlanClient plan(node);
  ServiceClient<StepRequest, StepResponse> step(node, &eyeplant_interfaces_srv_dds__Step_Request__desc,
                                                &eyeplant_interfaces_srv_dds__Step_Response__desc, "eyeplant/step");
  ASSERT_TRUE(plan.available(10s)) << "no request reader and reply writer with the same serviceid" << plan.matches();
  ASSERT_TRUE(step.available(10s));

  // a linear plan to 10 deg right, 5 deg up: its physics ends where the goal's rotation vector says
  PlanRequest req{};
  set(req.planner, "linear");
  req.goal = {0.0, -std::tan(5.0 / 2 * M_PI / 180), -std::tan(10.0 / 2 * M_PI / 180)};
  req.hold_ms = 150;
  ASSERT_TRUE(plan.call(req, 30s, [&](const PlanResponse& r) {
    EXPECT_EQ(r.status, 0) << r.message;
    EXPECT_STREQ(r.server_id, "ros2srv");
    EXPECT_GT(r.duration_ms, 0);
    ASSERT_GT(r.commands._length, 0u);
    ASSERT_EQ(r.trajectory._length, r.commands._length + 1);
    const double* end = r.trajectory._buffer[r.trajectory._length - 1].r;
    EXPECT_NEAR(-2 * std::atan(end[2]) * 180 / M_PI, 10.0, 0.3);  // azimuth
    EXPECT_NEAR(-2 * std::atan(end[1]) * 180 / M_PI, 5.0, 0.3);   // elevation
    EXPECT_NEAR(r.final_error_deg, 0.0, 0.3);
  })) << "no plan reply with this client's guid and sequence number";

  // a bad request: the reply says why, with its code
  set(req.planner, "nonesuch");
  ASSERT_TRUE(plan.call(req, 10s, [&](const PlanResponse& r) {
    EXPECT_EQ(r.status, 1);  // STATUS_INVALID_REQUEST
    EXPECT_NE(std::string(r.message).find("nonesuch"), std::string::npos) << r.message;
  }));

  // a step session: 40 ms at the resting command, then 40 more in the same session
  std::vector<Angles> commands(40);
  for (auto& c : commands)
    for (double& u : c.u) u = 2.0;
  StepRequest s{};
  s.commands._buffer = commands.data();
  s.commands._length = s.commands._maximum = static_cast<uint32_t>(commands.size());
  uint64_t session = 0;
  ASSERT_TRUE(step.call(s, 10s, [&](const StepResponse& r) {
    EXPECT_EQ(r.status, 0) << r.message;
    EXPECT_EQ(r.states._length, 41u);
    session = r.session;
  }));
  ASSERT_NE(session, 0u);
  s.session = session;
  ASSERT_TRUE(step.call(s, 10s, [&](const StepResponse& r) {
    EXPECT_EQ(r.status, 0) << r.message;
    EXPECT_EQ(r.session, session);
    ASSERT_EQ(r.states._length, 41u);
    EXPECT_DOUBLE_EQ(r.states._buffer[0].t_ms, 40.0);  // the session went on where it was
  }));

  // /eyeplant/status: reliable, transient local
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  const dds_entity_t status = dds_create_reader(
      node.get(), node.topic(&eyeplant_interfaces_msg_dds__ServerStatus__desc, "rt/eyeplant/status"), q, nullptr);
  dds_delete_qos(q);
  std::string capabilities;
  EXPECT_TRUE(eventually(
      [&] {
        void* samples[1] = {nullptr};
        dds_sample_info_t info;
        if (dds_take(status, samples, &info, 1, 1) == 1) {
          if (info.valid_data)
            capabilities = static_cast<const eyeplant_interfaces_msg_dds__ServerStatus_*>(samples[0])->capabilities;
          dds_return_loan(status, samples, 1);
        }
        return !capabilities.empty();
      },
      10s));
  EXPECT_NE(capabilities.find("ros2"), std::string::npos) << capabilities;
  EXPECT_NE(capabilities.find("plan:"), std::string::npos) << capabilities;
}

TEST(Ros2, WithoutTheOptionNothingAnswersInTheDefaultPartition) {
  const int domain = 176;
  auto srv = server(domain, false, "plainsrv");
  Node node(domain);
  PlanClient plan(node);
  EXPECT_FALSE(plan.available(3s));
}

TEST(Ros2, TheRobotStreamsReadAsRosTopics) {
  const int domain = 177;
  const std::string dir = eyeplant::test::test_dir("ros2robot");
  Process bridge({EYEPLANT_BIN, "bridge", "--robot", "emulated", "--domain", std::to_string(domain), "--dds-config",
                  EYEPLANT_DDS_CONFIG},
                 dir + "/bridge.log");
  Node node(domain);
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);  // `ros2 topic echo` matches the publisher's QoS
  const dds_entity_t state = dds_create_reader(
      node.get(), node.topic(&eyeplant_interfaces_msg_dds__EyeState__desc, "rt/eyeplant/robot/eye_state"), q, nullptr);
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  const dds_entity_t status = dds_create_reader(
      node.get(), node.topic(&eyeplant_interfaces_msg_dds__RobotStatus__desc, "rt/eyeplant/robot/status"), q, nullptr);
  dds_delete_qos(q);
  std::vector<uint64_t> sequences;
  std::string robot;
  EXPECT_TRUE(eventually(
      [&] {
        void* samples[1] = {nullptr};
        dds_sample_info_t info;
        while (dds_take(state, samples, &info, 1, 1) == 1) {
          const auto* m = static_cast<const eyeplant_interfaces_msg_dds__EyeState_*>(samples[0]);
          if (info.valid_data && std::isfinite(m->r[0]) && std::isfinite(m->motor[0]))
            sequences.push_back(m->sequence_number);
          dds_return_loan(state, samples, 1);
        }
        if (dds_take(status, samples, &info, 1, 1) == 1) {
          if (info.valid_data) robot = static_cast<const eyeplant_interfaces_msg_dds__RobotStatus_*>(samples[0])->robot;
          dds_return_loan(status, samples, 1);
        }
        return sequences.size() >= 20 && !robot.empty();
      },
      15s))
      << bridge.output();
  EXPECT_EQ(robot, "emulated");
  for (std::size_t i = 1; i < sequences.size(); ++i) EXPECT_GT(sequences[i], sequences[i - 1]);
}
