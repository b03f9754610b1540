#include "eyeplant/pretension/equilibrium_map.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/plant/cache.hpp"
#include "eyeplant/plant/plant_config.hpp"

namespace eyeplant {

namespace {
constexpr const char* kFormat = "eyeplant-equilibria/1";

std::filesystem::path cache_file(const PretensionSolver& solver, int n) {
  const PlantParams& p = solver.model().params();
  char name[96];
  std::snprintf(name, sizeof name, "equilibria-n%d-theta%.4g-floor%.4g-range%.4g.json", n, solver.options().theta,
                p.ranges.tension_floor, p.ranges.goal_range);
  return plant_cache_dir(p) / name;
}
}  // namespace

Vec3 EquilibriumMap::node(int iy, int iz) const {
  const double step = n_ > 1 ? 2.0 * range_ / (n_ - 1) : 0.0;
  return Vec3(0.0, -range_ + iy * step, -range_ + iz * step);
}

EquilibriumMap EquilibriumMap::build(const PretensionSolver& solver, int n) {
  if (n < 1) throw std::invalid_argument("equilibrium map: the grid needs at least one node per axis");
  EquilibriumMap map;
  map.n_ = n;
  map.range_ = solver.model().params().ranges.goal_range;
  map.u_.resize(static_cast<std::size_t>(n) * n);
  // Row by row, each solve warm-started from the last node held.
  const Vec6* last = nullptr;
  for (int iy = 0; iy < n; ++iy)
    for (int iz = 0; iz < n; ++iz) {
      try {
        map.u_[iy * n + iz] = solver.solve(map.node(iy, iz), last).u;
        last = &*map.u_[iy * n + iz];
      } catch (const PretensionError&) {
      }
    }
  return map;
}

int EquilibriumMap::held() const {
  int k = 0;
  for (const auto& u : u_) k += u.has_value();
  return k;
}

const Vec6* EquilibriumMap::nearest(const Vec3& r) const {
  const Vec6* best = nullptr;
  double best_d = INFINITY;
  for (int iy = 0; iy < n_; ++iy)
    for (int iz = 0; iz < n_; ++iz) {
      const auto& u = u_[iy * n_ + iz];
      if (!u) continue;
      const double d = (node(iy, iz) - r).squaredNorm();
      if (d < best_d) best_d = d, best = &*u;
    }
  return best;
}

Pretension EquilibriumMap::solve(const PretensionSolver& solver, const Vec3& r) const {
  return solver.solve(r, nearest(r));
}

void EquilibriumMap::save(const std::filesystem::path& path, const PretensionSolver& solver) const {
  const PlantParams& p = solver.model().params();
  nlohmann::json j = {{"format", kFormat},
                      {"plant_hash", plant_hash(p)},
                      {"theta_rad", solver.options().theta},
                      {"tension_floor_N", p.ranges.tension_floor},
                      {"range_half_rad", range_},
                      {"n", n_}};
  j["u_rad"] = nlohmann::json::array();
  for (const auto& u : u_)
    j["u_rad"].push_back(u ? nlohmann::json(std::vector<double>(u->data(), u->data() + kCables)) : nlohmann::json());
  write_file_atomically(path, j.dump());  // never a half-written cache, and two processes never share a temporary
}

EquilibriumMap EquilibriumMap::load(const std::filesystem::path& path, const PretensionSolver& solver) {
  const PlantParams& p = solver.model().params();
  std::ifstream in(path);
  if (!in) throw std::runtime_error("equilibrium map '" + path.string() + "' cannot be read");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
    if (j.at("format") != kFormat) throw std::runtime_error("unknown format");
  } catch (const std::exception& e) {
    throw std::runtime_error("equilibrium map '" + path.string() + "' is corrupt: " + e.what());
  }
  if (j.at("plant_hash") != plant_hash(p))
    throw std::runtime_error("equilibrium map '" + path.string() + "' belongs to another plant");
  if (j.at("theta_rad").get<double>() != solver.options().theta ||
      j.at("tension_floor_N").get<double>() != p.ranges.tension_floor)
    throw std::runtime_error("equilibrium map '" + path.string() + "' was built for another theta or tension floor");
  EquilibriumMap map;
  try {
    map.n_ = j.at("n").get<int>();
    map.range_ = j.at("range_half_rad").get<double>();
    const auto& arr = j.at("u_rad");
    if (map.n_ < 1 || arr.size() != static_cast<std::size_t>(map.n_) * map.n_)
      throw std::runtime_error("grid size mismatch");
    for (const auto& u : arr) {
      if (u.is_null()) {
        map.u_.emplace_back();
        continue;
      }
      const auto v = u.get<std::vector<double>>();
      if (v.size() != kCables) throw std::runtime_error("a node has the wrong number of motor angles");
      map.u_.emplace_back(Eigen::Map<const Vec6>(v.data()));
    }
  } catch (const std::exception& e) {
    throw std::runtime_error("equilibrium map '" + path.string() + "' is corrupt: " + e.what());
  }
  return map;
}

EquilibriumMap EquilibriumMap::cached(const PretensionSolver& solver, int n) {
  const std::filesystem::path path = cache_file(solver, n);
  if (std::filesystem::exists(path)) {
    try {
      return load(path, solver);
    } catch (const std::runtime_error&) {
      // a stale or corrupt cache is rebuilt below
    }
  }
  EquilibriumMap map = build(solver, n);
  map.save(path, solver);
  return map;
}

}  // namespace eyeplant
