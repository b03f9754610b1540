// Typed readers and writers of one topic (as cyclonedds-cxx binds a reader to its sample type): made with the QoS
// the topic's kind needs (the set_*_qos functions of topics.hpp and robot_topics.hpp), owned as an Entity, taking
// into and writing from the sample type `Msg` alone. Every reader and writer of eyeplant is made here.
#pragma once

#include <optional>
#include <string>
#include <utility>

#include "eyeplant/wire/entity.hpp"

namespace eyeplant::wire {

// A reader of `topic` (of type Msg: another does not compile) in `parent` (a participant or subscriber) with QoS `qos`;
// `listener` (optional) is copied by the reader. `what` names it in the error when DDS refuses it.
template <class Msg>
class Reader {
 public:
  Reader() = default;
  Reader(dds_entity_t parent, const Topic<Msg>& topic, const Qos& qos, const std::string& what,
         const dds_listener_t* listener = nullptr)
      : e_(dds_create_reader(parent, topic.get(), qos.get(), listener), what) {}
  dds_entity_t get() const { return e_.get(); }
  explicit operator bool() const { return static_cast<bool>(e_); }

  // Every sample held now, as wire::take_each: fn(const Msg&, const dds_sample_info_t&), invalid ones too.
  template <class Fn>
  std::size_t take_each(Fn&& fn) const {
    return wire::take_each<Msg>(e_.get(), std::forward<Fn>(fn));
  }
  // The newest valid sample of an alive instance, read (left in the reader), if any.
  std::optional<Msg> read_newest() const { return wire::read_newest<Msg>(e_.get()); }

 private:
  Entity e_;
};

// A writer of `topic` (of type Msg) in `parent` (a participant or publisher) with QoS `qos`.
template <class Msg>
class Writer {
 public:
  Writer() = default;
  Writer(dds_entity_t parent, const Topic<Msg>& topic, const Qos& qos, const std::string& what)
      : e_(dds_create_writer(parent, topic.get(), qos.get(), nullptr), what) {}
  dds_entity_t get() const { return e_.get(); }
  explicit operator bool() const { return static_cast<bool>(e_); }

  // DDS's return code (DDS_RETCODE_TIMEOUT when a writer of set_reply_qos finds its history full).
  dds_return_t write(const Msg& m) const { return dds_write(e_.get(), &m); }

 private:
  Entity e_;
};

}  // namespace eyeplant::wire
