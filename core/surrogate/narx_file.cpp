#include "eyeplant/surrogate/narx_file.hpp"

#include <fstream>
#include <stdexcept>

#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/common/hash.hpp"

namespace eyeplant {

namespace {
template <class V>
std::vector<double> list(const V& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

template <class V>
void fill(V& v, const nlohmann::json& j, const char* field) {
  const auto x = j.at(field).get<std::vector<double>>();
  if (static_cast<Eigen::Index>(x.size()) != v.size())
    throw std::runtime_error(std::string("field '") + field + "' has the wrong size");
  for (Eigen::Index i = 0; i < v.size(); ++i) v(i) = x[i];
}

// Over the canonical dump of everything but the checksum (nlohmann's objects keep their keys sorted and its
// doubles round-trip, so a file read back dumps as it was written).
std::string checksum_of(nlohmann::json j) {
  j.erase("checksum");
  return hash_hex(j.dump());
}

// The checksum and the recipe a file must carry (throws what is wrong, for the "corrupt" sentence).
void check_integrity(const nlohmann::json& j, const std::string& expected_recipe) {
  if (!j.contains("checksum")) {
    if (expected_recipe.empty()) return;  // a file written before checksums, named by the user
    throw std::runtime_error("it carries no checksum");
  }
  if (!j.at("checksum").is_string() || j.at("checksum").get<std::string>() != checksum_of(j))
    throw std::runtime_error("its checksum does not match its content (altered after it was written)");
  if (!expected_recipe.empty() && j.value("recipe", std::string()) != expected_recipe)
    throw std::runtime_error("it was trained by recipe '" + j.value("recipe", std::string()) + "', not '" +
                             expected_recipe + "'");
}
}  // namespace

void save_narx(const std::filesystem::path& path, const NarxModel& m, const nlohmann::json& info,
               const std::string& recipe) {
  nlohmann::json j = {{"format", kNarxFormat},
                      {"plant_hash", m.plant_hash},
                      {"step_ms", m.step_ms},
                      {"lags", kNarxLags},
                      {"hidden", m.hidden},
                      {"in_mean", list(m.in_mean)},
                      {"in_scale", list(m.in_scale)},
                      {"out_scale", list(m.out_scale)},
                      {"state_scale", list(m.state_scale)},
                      {"weights", list(m.weights())},
                      {"info", info}};
  if (!recipe.empty()) j["recipe"] = recipe;
  j["checksum"] = checksum_of(j);
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  write_file_atomically(path, j.dump());  // readers never see a half-written file; two writers never collide
}

NarxModel load_narx(const std::filesystem::path& path, const std::string& expected_hash, nlohmann::json* info,
                    const std::string& expected_recipe) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read the surrogate file '" + path.string() + "'");
  NarxModel m;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.at("format") != kNarxFormat) throw std::runtime_error("unknown format " + j.at("format").dump());
    check_integrity(j, expected_recipe);
    if (j.at("lags").get<int>() != kNarxLags) throw std::runtime_error("it has another number of lags");
    m.plant_hash = j.at("plant_hash").get<std::string>();
    m.step_ms = j.at("step_ms").get<int>();
    const int hidden = j.at("hidden").get<int>();
    if (hidden < 1 || hidden > kNarxMaxHidden || m.step_ms < 1) throw std::runtime_error("its sizes are out of range");
    m.initialize(hidden, 0);
    fill(m.in_mean, j, "in_mean");
    fill(m.in_scale, j, "in_scale");
    fill(m.out_scale, j, "out_scale");
    fill(m.state_scale, j, "state_scale");
    Eigen::VectorXd w(m.weight_count());
    fill(w, j, "weights");
    if (!w.allFinite() || !m.in_scale.allFinite() || (m.in_scale.array() <= 0).any())
      throw std::runtime_error("it holds non-finite numbers");
    m.set_weights(w);
    if (info) *info = j.value("info", nlohmann::json::object());
  } catch (const std::exception& e) {
    throw std::runtime_error("the surrogate file '" + path.string() + "' is corrupt: " + e.what());
  }
  if (!expected_hash.empty() && m.plant_hash != expected_hash)
    throw std::runtime_error("the surrogate file '" + path.string() + "' was trained on another plant (plant hash " +
                             m.plant_hash + "; this plant's is " + expected_hash + ")");
  return m;
}

}  // namespace eyeplant
