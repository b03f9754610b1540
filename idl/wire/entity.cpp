#include "eyeplant/wire/entity.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

namespace eyeplant::wire {

namespace {
std::string explain(dds_return_t rc) {
  std::string s = dds_strretcode(rc);
  if (rc == DDS_RETCODE_NOT_ALLOWED_BY_SECURITY)
    s += " (the DDS Security permissions of this participant do not allow it)";
  return s;
}
}  // namespace

DdsError::DdsError(const std::string& what, dds_return_t rc) : std::runtime_error(what + ": " + explain(rc)), rc_(rc) {}

dds_return_t check(dds_return_t rc, const std::string& what) {
  if (rc < 0) throw DdsError(what, rc);
  return rc;
}

Entity::Entity(dds_entity_t handle, const std::string& what) : h_(handle) {
  if (handle < 0) {
    h_ = 0;
    throw DdsError(what, handle);
  }
}

Entity& Entity::operator=(Entity&& o) noexcept {
  if (this != &o) {
    reset();
    h_ = o.h_;
    o.h_ = 0;
  }
  return *this;
}

void Entity::reset() {
  if (h_ > 0) dds_delete(h_);
  h_ = 0;
}

Entity create_topic(dds_entity_t participant, const dds_topic_descriptor_t* desc, const char* name) {
  return Entity(dds_create_topic(participant, desc, name, nullptr, nullptr), std::string("creating topic ") + name);
}

Participant::Participant(dds_domainid_t domain, const std::string& config_path) : domain_id_(domain) {
  if (!config_path.empty()) {
    std::ifstream in(config_path);
    if (!in) throw std::runtime_error("cannot read the DDS configuration '" + config_path + "'");
    std::stringstream xml;
    xml << in.rdbuf();
    secure_ = xml.str().find("<Security>") != std::string::npos;
    const dds_entity_t d = dds_create_domain(domain, xml.str().c_str());
    // another participant of this process made the domain already: it is shared, with its configuration
    if (d != DDS_RETCODE_PRECONDITION_NOT_MET)
      domain_ = Entity(d, "creating DDS domain " + std::to_string(domain) + " from '" + config_path + "'");
  }
  const dds_entity_t p = dds_create_participant(domain, nullptr, nullptr);
  if (p < 0 && secure_)
    throw DdsError(
        "creating a DDS participant in domain " + std::to_string(domain) + " with the DDS Security of '" + config_path +
            "' (an identity certificate that is expired, not yet valid or not signed by the configured CA, or a "
            "permissions document that does not name it, is refused; Cyclone's log line above says which)",
        p);
  participant_ = Entity(p, "creating a DDS participant in domain " + std::to_string(domain));
}

std::optional<dds_guid_t> writer_participant(dds_entity_t reader, dds_instance_handle_t publication) {
  dds_builtintopic_endpoint_t* ep = dds_get_matched_publication_data(reader, publication);
  if (!ep) return std::nullopt;
  const dds_guid_t g = ep->participant_key;
  dds_builtintopic_free_endpoint(ep);
  return g;
}

namespace {
// Every handle dds_get_matched_publications or dds_get_matched_subscriptions lists, however many there are
// (the count may grow between the calls).
std::vector<dds_instance_handle_t> all_matched(dds_return_t (*list)(dds_entity_t, dds_instance_handle_t*, size_t),
                                               dds_entity_t e, const char* what) {
  std::vector<dds_instance_handle_t> h(16);
  for (;;) {
    const dds_return_t n = list(e, h.data(), h.size());
    if (n < 0) throw DdsError(what, n);
    if (static_cast<std::size_t>(n) <= h.size()) return {h.begin(), h.begin() + n};
    h.resize(static_cast<std::size_t>(n) + 16);
  }
}
}  // namespace

std::vector<dds_instance_handle_t> matched_publications(dds_entity_t reader) {
  return all_matched(dds_get_matched_publications, reader, "listing the writers a reader matches");
}

std::vector<dds_guid_t> matched_reader_participants(dds_entity_t writer) {
  std::vector<dds_guid_t> out;
  for (const dds_instance_handle_t h :
       all_matched(dds_get_matched_subscriptions, writer, "listing the readers a writer matches"))
    if (dds_builtintopic_endpoint_t* ep = dds_get_matched_subscription_data(writer, h)) {
      out.push_back(ep->participant_key);
      dds_builtintopic_free_endpoint(ep);
    }
  return out;
}

bool wait_for_reader_of(dds_entity_t writer, const dds_guid_t& participant, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    for (const dds_guid_t& g : matched_reader_participants(writer))
      if (std::memcmp(&g, &participant, sizeof participant) == 0) return true;
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

uint32_t matched_readers(dds_entity_t writer) {
  dds_publication_matched_status_t st;
  check(dds_get_publication_matched_status(writer, &st), "reading the publication-matched status");
  return st.current_count;
}

}  // namespace eyeplant::wire
