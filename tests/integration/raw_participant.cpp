#include "raw_participant.hpp"

#include <stdexcept>
#include <thread>

namespace eyeplant::test {

using namespace eyeplant::wire;

RawParticipant::RawParticipant(int domain, const std::string& dds_config, const std::string& server_id,
                               bool with_readers)
    : participant_(static_cast<dds_domainid_t>(domain), dds_config),
      topics_(participant_.get()),
      pub_(make_publisher(participant_.get(), server_partition(server_id))) {
  dds_guid_t me;
  check(dds_get_guid(participant_.get(), &me), "reading the raw participant's GUID");
  sub_ = make_subscriber(participant_.get(), reply_partition(server_id, me));
  Qos rpc;
  set_rpc_qos(rpc.get());
  plan_writer_ = {pub_.get(), topics_.plan_request, rpc, "creating a raw plan writer"};
  step_writer_ = {pub_.get(), topics_.step_request, rpc, "creating a raw step writer"};
  if (!with_readers) return;
  plan_reader_ = {sub_.get(), topics_.plan_reply, rpc, "creating a raw plan reader"};
  step_reader_ = {sub_.get(), topics_.step_reply, rpc, "creating a raw step reader"};
}

void RawParticipant::wait_matched(std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (matched_readers(plan_writer_.get()) == 0 || matched_readers(step_writer_.get()) == 0) {
    if (std::chrono::steady_clock::now() > until)
      throw std::runtime_error("the raw participant did not match the server");
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

void RawParticipant::write(const PlanRequestMsg& m) { check(plan_writer_.write(m), "writing a raw plan request"); }
void RawParticipant::write(const StepRequestMsg& m) { check(step_writer_.write(m), "writing a raw step request"); }

void RawParticipant::take_plan_replies(std::uint64_t client_id, const std::function<bool(const PlanReplyMsg&)>& each,
                                       std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  bool done = false;
  while (!done && std::chrono::steady_clock::now() < until) {
    plan_reader_.take_each([&](const PlanReplyMsg& m, const dds_sample_info_t& info) {
      if (!done && info.valid_data && m.header.client_id == client_id) done = each(m);
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

std::optional<StepAnswer> RawParticipant::step_reply(std::uint64_t client_id, std::int64_t sequence,
                                                     std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  std::optional<StepAnswer> got;
  while (!got && std::chrono::steady_clock::now() < until) {
    step_reader_.take_each([&](const StepReplyMsg& m, const dds_sample_info_t& info) {
      if (info.valid_data && m.header.client_id == client_id && m.header.sequence_number == sequence)
        got = step_answer_from(m);
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return got;
}

void RawParticipant::take_step_replies(const std::function<bool(const StepAnswer&)>& each,
                                       std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  bool done = false;
  while (!done && std::chrono::steady_clock::now() < until) {
    step_reader_.take_each([&](const StepReplyMsg& m, const dds_sample_info_t& info) {
      if (!done && info.valid_data) done = each(step_answer_from(m));
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

}  // namespace eyeplant::test
