#include "eyeplant/planners/atlas/atlas_file.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>

#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/common/file_lock.hpp"
#include "eyeplant/common/hash.hpp"
#include "eyeplant/planners/basis.hpp"
#include "eyeplant/plant/cache.hpp"

namespace eyeplant {

namespace {
// Over the canonical dump of everything but the checksum (as the surrogate's file: keys sorted, doubles round-trip).
std::string checksum_of(nlohmann::json j) {
  j.erase("checksum");
  return hash_hex(j.dump());
}

AtlasNode node_from(const nlohmann::json& j, std::size_t i) {
  if (j.is_null()) return {};
  AtlasNode n;
  n.duration_ms = j.at("duration_ms").get<int>();
  n.cost = j.at("cost").get<double>();
  const auto w = j.at("weights").get<std::vector<double>>();
  if (n.duration_ms < 1 || w.size() != static_cast<std::size_t>(kCables * basis_size(n.duration_ms)))
    throw std::runtime_error("node " + std::to_string(i) + " has a duration and weights of sizes that do not agree");
  n.weights = Eigen::Map<const Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(w.size()));
  if (!n.weights.allFinite() || !std::isfinite(n.cost))
    throw std::runtime_error("node " + std::to_string(i) + " holds non-finite numbers");
  return n;
}
}  // namespace

void save_atlas(const std::filesystem::path& path, const PlanAtlas& atlas) {
  nlohmann::json nodes = nlohmann::json::array();
  for (const AtlasNode& n : atlas.nodes())
    nodes.push_back(n.solved() ? nlohmann::json{{"duration_ms", n.duration_ms},
                                                {"cost", n.cost},
                                                {"weights", std::vector<double>(n.weights.data(),
                                                                                n.weights.data() + n.weights.size())}}
                               : nlohmann::json(nullptr));
  nlohmann::json j = {{"format", kAtlasFormat},
                      {"key", atlas.key()},
                      {"start_nodes", atlas.grid().start_nodes},
                      {"goal_nodes", atlas.grid().goal_nodes},
                      {"range_half_rad", atlas.range()},
                      {"build_seconds", atlas.build_seconds()},
                      {"nodes", nodes}};
  j["checksum"] = checksum_of(j);
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  write_file_atomically(path, j.dump());
}

PlanAtlas load_atlas(const std::filesystem::path& path, const std::string& expected_key) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read the plan atlas file '" + path.string() + "'");
  std::optional<PlanAtlas> atlas;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.at("format") != kAtlasFormat) throw std::runtime_error("unknown format " + j.at("format").dump());
    if (!j.contains("checksum") || !j.at("checksum").is_string() ||
        j.at("checksum").get<std::string>() != checksum_of(j))
      throw std::runtime_error("its checksum does not match its content (altered after it was written)");
    const AtlasGrid grid{j.at("start_nodes").get<int>(), j.at("goal_nodes").get<int>()};
    if (grid.start_nodes < 1 || grid.start_nodes > 64 || grid.goal_nodes < 2 || grid.goal_nodes > 64)
      throw std::runtime_error("its grid is out of range");
    const nlohmann::json& nodes = j.at("nodes");
    std::vector<AtlasNode> read;
    for (std::size_t i = 0; i < nodes.size(); ++i) read.push_back(node_from(nodes[i], i));
    atlas.emplace(j.at("key").get<std::string>(), grid, j.at("range_half_rad").get<double>(), std::move(read),
                  j.at("build_seconds").get<double>());
  } catch (const std::exception& e) {
    throw std::runtime_error("the plan atlas file '" + path.string() + "' is corrupt: " + e.what());
  }
  if (!expected_key.empty() && atlas->key() != expected_key)
    throw std::runtime_error("the plan atlas file '" + path.string() +
                             "' was built for another plant, planner or grid (key " + atlas->key() +
                             "; this planner's is " + expected_key + ")");
  return std::move(*atlas);
}

std::filesystem::path cached_atlas_path(const ShootingPlanner& planner, const AtlasGrid& grid) {
  return plant_cache_dir(planner.pretension().model().params()) /
         ("atlas-" + planner.name() + "-" + atlas_key(planner, grid) + ".json");
}

std::optional<PlanAtlas> cached_atlas(const ShootingPlanner& planner, const AtlasGrid& grid) {
  const std::filesystem::path path = cached_atlas_path(planner, grid);
  if (!std::filesystem::exists(path)) return std::nullopt;
  try {
    return load_atlas(path, atlas_key(planner, grid));
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

PlanAtlas load_or_build_atlas(const ShootingPlanner& planner, const AtlasGrid& grid, int threads, const AtlasLog& log,
                              const AtlasFraction& fraction, const std::atomic<bool>* cancel) {
  const std::filesystem::path path = cached_atlas_path(planner, grid);
  if (std::optional<PlanAtlas> a = cached_atlas(planner, grid)) return std::move(*a);
  const FileLock lock(path.string() + ".lock", [&] {
    if (log) log("another process is building the plan atlas of " + planner.name() + "; waiting for it");
  });
  if (std::filesystem::exists(path)) {
    try {
      return load_atlas(path, atlas_key(planner, grid));
    } catch (const std::exception& e) {
      if (log) log("warning: " + std::string(e.what()) + "; built again");
    }
  }
  if (log)
    log("no plan atlas of " + planner.name() + " yet: building it (" + std::to_string(grid.start_nodes) +
        "^2 starts x " + std::to_string(grid.goal_nodes) + "^2 goals, once; cached at " + path.string() + ")");
  PlanAtlas atlas = PlanAtlas::build(planner, grid, threads, fraction, cancel);
  save_atlas(path, atlas);
  if (log)
    log("plan atlas of " + planner.name() + ": " + std::to_string(atlas.solved()) + " of " +
        std::to_string(atlas.nodes().size()) + " plans solved in " + std::to_string(atlas.build_seconds()) + " s");
  return atlas;
}

}  // namespace eyeplant
