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

uint32_t matched_readers(dds_entity_t writer);
// The remote writers `reader` matches now, and the participants of the readers `writer` matches now (all of
// them, however many).
std::vector<dds_instance_handle_t> matched_publications(dds_entity_t reader);
std::vector<dds_guid_t> matched_reader_participants(dds_entity_t writer);

}  // namespace eyeplant::wire
