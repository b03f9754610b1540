#include "view/live_feed.hpp"

#include "eyeplant/io/view_scene.hpp"
#include "eyeplant/wire/robot_convert.hpp"
#include "eyeplant/wire/robot_topics.hpp"
#include "eyeplant/wire/service/convert.hpp"
#include "eyeplant/wire/topics.hpp"

namespace eyeplant::view {

namespace {
// best effort, keep last 1: the view takes the newest state and never holds back a writer
void set_view_qos(const wire::Qos& q) {
  dds_qset_reliability(q.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 1);
}
}  // namespace

LiveFeed::LiveFeed(const PlantModel& model, dds_domainid_t domain, const std::string& dds_config)
    : model_(model), participant_(domain, dds_config) {
  const dds_entity_t p = participant_.get();
  state_topic_ = {p, wire::kEyeStateTopic};
  step_topic_ = {p, wire::kStepReplyTopic};
  step_subscriber_ = wire::make_subscriber(p, "eyeplant.*");  // every server's replies to every client
  wire::Qos q;
  set_view_qos(q);
  state_reader_ = {p, state_topic_, q, "creating the eye-state reader of the live view"};
  step_reader_ = {step_subscriber_.get(), step_topic_, q, "creating the step-reply reader of the live view"};
  waitset_ = wire::Entity(dds_create_waitset(p), "creating a waitset");
  guard_ = wire::Entity(dds_create_guardcondition(p), "creating a guard condition");
  wire::check(dds_set_status_mask(state_reader_.get(), DDS_DATA_AVAILABLE_STATUS), "watching the eye state");
  wire::check(dds_set_status_mask(step_reader_.get(), DDS_DATA_AVAILABLE_STATUS), "watching the step replies");
  wire::check(dds_waitset_attach(waitset_.get(), state_reader_.get(), 0), "attaching the eye-state reader");
  wire::check(dds_waitset_attach(waitset_.get(), step_reader_.get(), 1), "attaching the step-reply reader");
  wire::check(dds_waitset_attach(waitset_.get(), guard_.get(), 2), "attaching the guard");
  thread_ = std::jthread([this] { loop(); });
}

LiveFeed::~LiveFeed() {
  thread_.request_stop();
  dds_set_guardcondition(guard_.get(), true);
  thread_.join();
}

void LiveFeed::loop() {
  while (!thread_.get_stop_token().stop_requested()) {
    dds_waitset_wait(waitset_.get(), nullptr, 0, DDS_MSECS(200));
    state_reader_.take_each([&](const wire::EyeStateMsg& m, const dds_sample_info_t& info) {
      if (!info.valid_data) return;
      const wire::EyeState e = wire::eye_state_from(m);
      if (first_stamp_ns_ == 0) first_stamp_ns_ = e.stamp_ns;
      Sample s;
      s.t_ms = 1e-6 * static_cast<double>(e.stamp_ns - first_stamp_ns_);
      s.r = e.r;
      s.omega = e.w;
      s.tension = e.tension;
      for (int c = 0; c < kCables && e.has_tension; ++c)
        if (e.tension(c) <= 0.0) s.slack_mask = static_cast<std::uint8_t>(s.slack_mask | (1u << c));
      publish(s, &e.motor, e.has_tension, "robot");
    });
    step_reader_.take_each([&](const wire::StepReplyMsg& m, const dds_sample_info_t& info) {
      if (!info.valid_data || m.states._length == 0) return;
      publish(wire::sample_from(m.states._buffer[m.states._length - 1]), nullptr, true, "step");
    });
  }
}

void LiveFeed::publish(const Sample& s, const Vec6* u, bool tensions_known, const char* source) {
  nlohmann::json f = view_frame(model_, s, tensions_known, u);
  f["type"] = "state";
  f["source"] = source;
  std::string text = f.dump();
  {
    std::lock_guard lock(mutex_);
    frame_ = std::move(text);
    ++version_;
  }
  changed_.notify_all();
}

bool LiveFeed::newer(std::uint64_t& version, std::string& frame_json, std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  if (!changed_.wait_for(lock, timeout, [&] { return version_ > version; })) return false;
  version = version_;
  frame_json = frame_;
  return true;
}

}  // namespace eyeplant::view
