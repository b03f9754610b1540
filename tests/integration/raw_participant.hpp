// A DDS participant that speaks the wire as any peer could, with the generated types and no client library:
// it writes whatever requests it is given (any header, any numbers) into a server's partition and reads every
// reply there. The hostile-client and fuzz tests are made of it.
#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "eyeplant/wire/reader_writer.hpp"
#include "eyeplant/wire/service/convert.hpp"

namespace eyeplant::test {

class RawParticipant {
 public:
  // with_readers false: a participant that never reads its replies (they can never be delivered to it)
  RawParticipant(int domain, const std::string& dds_config, const std::string& server_id, bool with_readers = true);

  // Waits until the server's request readers match this participant's writers (the server makes its reply
  // writers for this participant at its first request).
  void wait_matched(std::chrono::milliseconds timeout = std::chrono::seconds(10));
  void write(const wire::PlanRequestMsg& m);
  void write(const wire::StepRequestMsg& m);

  // Replies that carry this client id, taken as they come, until `done` or the timeout.
  void take_plan_replies(std::uint64_t client_id, const std::function<bool(const wire::PlanReplyMsg&)>& each,
                         std::chrono::milliseconds timeout);
  std::optional<wire::StepAnswer> step_reply(std::uint64_t client_id, std::int64_t sequence,
                                             std::chrono::milliseconds timeout);
  // Every step reply that comes here, whatever its header, until `each` says done or the timeout.
  void take_step_replies(const std::function<bool(const wire::StepAnswer&)>& each, std::chrono::milliseconds timeout);

 private:
  wire::Participant participant_;
  wire::Topics topics_;
  wire::Entity pub_, sub_;
  wire::Writer<wire::PlanRequestMsg> plan_writer_;
  wire::Writer<wire::StepRequestMsg> step_writer_;
  wire::Reader<wire::PlanReplyMsg> plan_reader_;
  wire::Reader<wire::StepReplyMsg> step_reader_;
};

}  // namespace eyeplant::test
