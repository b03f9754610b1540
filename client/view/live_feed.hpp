// The live source of `eyeplant view --live`: the robot bridge's eye_state stream and the replies of every step
// session in the domain, read best-effort (a slow page never holds back a writer), the newest state kept as a frame.
// Each client has reply writers of its own (wire/topics.hpp), which the view discovers when they appear: the very
// first reply of a new client may come before that and is not seen; a session that goes on stepping is followed.
#pragma once

#include <condition_variable>
#include <mutex>
#include <thread>

#include "eyeplant/plant/plant_model.hpp"
#include "eyeplant/sim/simulation.hpp"
#include "eyeplant/wire/reader_writer.hpp"
#include "eyeplant/wire/robot_topics.hpp"
#include "eyeplant/wire/topics.hpp"
#include "view/view_server.hpp"

namespace eyeplant::view {

class LiveFeed : public StateFeed {
 public:
  LiveFeed(const PlantModel& model, dds_domainid_t domain, const std::string& dds_config);
  ~LiveFeed() override;
  bool newer(std::uint64_t& version, std::string& frame_json, std::chrono::milliseconds timeout) override;

 private:
  void loop();
  void publish(const Sample& s, const Vec6* u, bool tensions_known, const char* source);

  const PlantModel& model_;
  wire::Participant participant_;
  wire::Topic<wire::EyeStateMsg> state_topic_;
  wire::Topic<wire::StepReplyMsg> step_topic_;
  wire::Entity step_subscriber_;
  wire::Reader<wire::EyeStateMsg> state_reader_;
  wire::Reader<wire::StepReplyMsg> step_reader_;
  wire::Entity waitset_, guard_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::uint64_t version_ = 0;
  std::string frame_;
  std::int64_t first_stamp_ns_ = 0;
  std::jthread thread_;
};

}  // namespace eyeplant::view
