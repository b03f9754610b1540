#include "wire/entity.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

namespace eyeplant::wire {

namespace {
std::string explain(dds_return_t rc) {
  std::string s = dds_strretcode(rc);
  if (rc == DDS_RETCODE_NOT_ALLOWED_BY_SECURITY) s += " (the DDS Security permissions of this participant do not allow it)";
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
    throw DdsError("creating a DDS participant in domain " + std::to_string(domain) + " with the DDS Security of '" + config_path +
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

bool wait_for_reader_of(dds_entity_t writer, const dds_guid_t& participant, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    dds_instance_handle_t handles[64];
    const dds_return_t n = dds_get_matched_subscriptions(writer, handles, 64);
    for (dds_return_t i = 0; i < std::min<dds_return_t>(n, 64); ++i) {
      dds_builtintopic_endpoint_t* ep = dds_get_matched_subscription_data(writer, handles[i]);
      if (!ep) continue;
      const bool same = std::memcmp(&ep->participant_key, &participant, sizeof participant) == 0;
      dds_builtintopic_free_endpoint(ep);
      if (same) return true;
    }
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
