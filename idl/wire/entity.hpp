// A thin RAII layer over Cyclone DDS's C API (the project has no C++ binding): every entity is deleted
// with its owner, every return code is checked, and a failure is an exception with DDS's own words.
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace eyeplant::wire {

class DdsError : public std::runtime_error {
 public:
  DdsError(const std::string& what, dds_return_t rc);
  dds_return_t code() const { return rc_; }

 private:
  dds_return_t rc_;
};

// Throws DdsError when rc < 0; returns rc otherwise.
dds_return_t check(dds_return_t rc, const std::string& what);

class Entity {
 public:
  Entity() = default;
  Entity(dds_entity_t handle, const std::string& what);  // throws on a negative handle
  ~Entity() { reset(); }
  Entity(Entity&& o) noexcept : h_(o.h_) { o.h_ = 0; }
  Entity& operator=(Entity&& o) noexcept;
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  dds_entity_t get() const { return h_; }
  explicit operator bool() const { return h_ > 0; }
  void reset();

 private:
  dds_entity_t h_ = 0;
};

// A topic of `desc` named `name` in `participant`.
Entity create_topic(dds_entity_t participant, const dds_topic_descriptor_t* desc, const char* name);

// The descriptor of the message type Msg (specialized beside each type's alias: topics.hpp, robot_topics.hpp).
template <class Msg>
struct TopicDescriptor;

// A topic of samples of type Msg, so that a reader or writer of another type does not compile (reader_writer.hpp).
template <class Msg>
class Topic {
 public:
  Topic() = default;
  Topic(dds_entity_t participant, const char* name)
      : e_(create_topic(participant, TopicDescriptor<Msg>::value, name)) {}
  dds_entity_t get() const { return e_.get(); }

 private:
  Entity e_;
};

class Qos {
 public:
  Qos() : q_(dds_create_qos()) {}
  ~Qos() { dds_delete_qos(q_); }
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  dds_qos_t* get() const { return q_; }

 private:
  dds_qos_t* q_;
};

// A domain with the configuration of `config_path` (Cyclone DDS XML; empty: Cyclone's defaults or
// CYCLONEDDS_URI) and one participant in it. Further participants of the same domain in one process share
// the first one's domain, which the first owns: it must be the last to go.
class Participant {
 public:
  Participant(dds_domainid_t domain, const std::string& config_path);
  dds_entity_t get() const { return participant_.get(); }
  dds_domainid_t domain() const { return domain_id_; }

 private:
  dds_domainid_t domain_id_;
  bool secure_ = false;
  Entity domain_;
  Entity participant_;
};

// The participant of the remote writer that wrote a sample read by `reader` (from the sample's
// publication handle); empty when it is not known (any more).
std::optional<dds_guid_t> writer_participant(dds_entity_t reader, dds_instance_handle_t publication);
// Waits until `writer` has matched a reader of participant `participant`: a reply written before that
// would be lost (discovery is not symmetric in time). False on timeout.
bool wait_for_reader_of(dds_entity_t writer, const dds_guid_t& participant, std::chrono::milliseconds timeout);

// Every sample `reader` holds now, taken in batches of loaned samples; fn(const Msg&, const dds_sample_info_t&)
// sees each, invalid ones too (info.valid_data false: an instance that went not-alive still carries its key). The
// loans go back when each batch is done, also when fn throws. Returns how many were taken.
template <class Msg, class Fn>
std::size_t take_each(dds_entity_t reader, Fn&& fn) {
  constexpr int32_t kBatch = 32;
  std::size_t taken = 0;
  for (;;) {
    void* samples[kBatch] = {nullptr};
    dds_sample_info_t infos[kBatch];
    const dds_return_t n = check(dds_take(reader, samples, infos, kBatch, kBatch), "taking samples");
    if (n == 0) return taken;
    struct Loan {
      dds_entity_t reader;
      void** samples;
      int32_t n;
      ~Loan() { dds_return_loan(reader, samples, n); }
    } loan{reader, samples, n};
    for (int32_t i = 0; i < n; ++i) fn(*static_cast<const Msg*>(samples[i]), infos[i]);
    taken += static_cast<std::size_t>(n);
    if (n < kBatch) return taken;
  }
}

// The newest valid sample of an alive instance that `reader` holds, read (left in the reader), if any.
template <class Msg>
std::optional<Msg> read_newest(dds_entity_t reader) {
  Msg m{};
  void* ptr = &m;
  dds_sample_info_t info;
  if (dds_read(reader, &ptr, &info, 1, 1) > 0 && info.valid_data && info.instance_state == DDS_IST_ALIVE) return m;
  return std::nullopt;
}

uint32_t matched_readers(dds_entity_t writer);
// The remote writers `reader` matches now, and the participants of the readers `writer` matches now (all of
// them, however many).
std::vector<dds_instance_handle_t> matched_publications(dds_entity_t reader);
std::vector<dds_guid_t> matched_reader_participants(dds_entity_t writer);

}  // namespace eyeplant::wire
