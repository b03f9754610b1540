#include "eyeplant/planners/atlas/plan_atlas.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "eyeplant/common/hash.hpp"
#include "eyeplant/planners/basis.hpp"

namespace eyeplant {

namespace {
constexpr const char* kAtlasVersion = "atlas/1";

// The node coordinate of index i of n over [-range, range] (0 for n = 1).
double coordinate(int i, int n, double range) { return n > 1 ? -range + 2.0 * range * i / (n - 1) : 0.0; }

// The cell of x on n nodes over [-range, range]: its lower index and the fraction toward the next (clamped inside).
std::pair<int, double> cell(double x, int n, double range) {
  if (n < 2) return {0, 0.0};
  const double pos = std::clamp((x + range) / (2.0 * range) * (n - 1), 0.0, static_cast<double>(n - 1));
  const int a = std::min(static_cast<int>(pos), n - 2);
  return {a, pos - a};
}
}  // namespace

std::optional<AtlasGrid> atlas_grid(const std::string& text) {
  if (text == "off") return std::nullopt;
  AtlasGrid g;
  char end = 0;
  if (std::sscanf(text.c_str(), "%d,%d%c", &g.start_nodes, &g.goal_nodes, &end) != 2 || g.start_nodes < 1 ||
      g.start_nodes > 64 || g.goal_nodes < 2 || g.goal_nodes > 64)
    throw std::invalid_argument("an atlas grid is START,GOAL nodes per axis (1..64 and 2..64), or off; got '" + text +
                                "'");
  return g;
}

std::string atlas_key_text(const ShootingPlanner& planner, const AtlasGrid& grid) {
  const ShootingOptions& o = planner.options();
  const PlantModel& model = planner.pretension().model();
  const CostWeights w = default_weights(planner.kind(), model.params().motor_noise.on(), GoalKind::Orientation);
  const DurationStrategy strategy = o.duration_strategy.value_or(planner_traits(planner.kind()).duration_strategy);
  std::ostringstream t;
  t.precision(17);
  t << kAtlasVersion << "; planner " << planner.name() << "; " << planner.dynamics().identity() << "; algorithm "
    << static_cast<int>(planner.algorithm()) << "; finite differences " << o.finite_differences << "; linear start "
    << o.linear_warm_start << "; evaluations " << o.max_evaluations << "; ftol " << o.ftol_rel << "; durations "
    << kDurationStrategyNames[static_cast<std::size_t>(strategy)] << "; pretension " << o.pretension.theta << ","
    << o.pretension.torque_tol << "," << o.pretension.max_evaluations << "; weights";
  for (double l : w.lambda) t << " " << l;
  t << " beta " << w.beta << " window " << w.window << "; range " << model.params().ranges.goal_range << "; grid "
    << grid.start_nodes << "x" << grid.goal_nodes;
  if (planner.algorithm() == BasisAlgorithm::GaussNewton) t << "; linearizations " << o.gauss_newton_iterations;
  return t.str();
}

std::string atlas_key(const ShootingPlanner& planner, const AtlasGrid& grid) {
  return hash_hex(atlas_key_text(planner, grid));
}

PlanAtlas::PlanAtlas(std::string key, AtlasGrid grid, double range, std::vector<AtlasNode> nodes, double build_seconds)
    : key_(std::move(key)), grid_(grid), range_(range), nodes_(std::move(nodes)), build_seconds_(build_seconds) {
  const std::size_t s = static_cast<std::size_t>(grid.start_nodes), g = static_cast<std::size_t>(grid.goal_nodes);
  if (grid.start_nodes < 1 || grid.goal_nodes < 2 || nodes_.size() != s * s * g * g || !(range > 0.0))
    throw std::invalid_argument("an atlas needs at least 1 start and 2 goal nodes per axis, a positive range, and " +
                                std::to_string(s * s * g * g) + " nodes (got " + std::to_string(nodes_.size()) + ")");
}

Vec3 PlanAtlas::start_of(std::size_t i) const {
  const int g2 = grid_.goal_nodes * grid_.goal_nodes, s = static_cast<int>(i) / g2;
  return {0.0, coordinate(s / grid_.start_nodes, grid_.start_nodes, range_),
          coordinate(s % grid_.start_nodes, grid_.start_nodes, range_)};
}

Vec3 PlanAtlas::goal_of(std::size_t i) const {
  const int g = static_cast<int>(i) % (grid_.goal_nodes * grid_.goal_nodes);
  return {0.0, coordinate(g / grid_.goal_nodes, grid_.goal_nodes, range_),
          coordinate(g % grid_.goal_nodes, grid_.goal_nodes, range_)};
}

int PlanAtlas::solved() const {
  return static_cast<int>(std::count_if(nodes_.begin(), nodes_.end(), [](const AtlasNode& n) { return n.solved(); }));
}

PlanAtlas PlanAtlas::build(const ShootingPlanner& planner, const AtlasGrid& grid, int threads,
                           const AtlasFraction& fraction, const std::atomic<bool>* cancel) {
  if (planner.warm_starts())
    throw std::logic_error("an atlas is built by a planner that plans cold (it has warm starts of its own)");
  const auto t0 = std::chrono::steady_clock::now();
  const double range = planner.pretension().model().params().ranges.goal_range;
  const std::size_t s = static_cast<std::size_t>(std::max(grid.start_nodes, 1)),
                    g = static_cast<std::size_t>(std::max(grid.goal_nodes, 2));
  PlanAtlas atlas(atlas_key(planner, grid), grid, range, std::vector<AtlasNode>(s * s * g * g), 0.0);
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex report;
  auto work = [&] {
    for (std::size_t i = next++; i < atlas.nodes_.size(); i = next++) {
      if (cancel && cancel->load()) return;
      PlanRequest req;
      req.start = atlas.start_of(i);
      req.goal = atlas.goal_of(i);
      const Plan p = planner.plan(req);
      if (p.ok()) atlas.nodes_[i] = {p.duration_ms, p.costs.total, p.basis_weights};
      const std::size_t d = ++done;
      if (fraction) {
        std::lock_guard lock(report);
        fraction(static_cast<double>(d) / static_cast<double>(atlas.nodes_.size()));
      }
    }
  };
  std::vector<std::thread> helpers;
  for (int t = 1; t < threads; ++t) helpers.emplace_back(work);
  work();
  for (std::thread& t : helpers) t.join();
  if (cancel && cancel->load())
    throw std::runtime_error("the plan atlas' build was cancelled (the process is stopping)");
  atlas.build_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return atlas;
}

std::optional<WarmStart> PlanAtlas::warm_start(const Vec3& start, const Vec3& goal) const {
  const int ns = grid_.start_nodes, ng = grid_.goal_nodes;
  // the 2 x 2 start cells and goal cells around the query, each corner's weight the product of its fractions
  const std::array<std::pair<int, double>, 4> c = {cell(start.y(), ns, range_), cell(start.z(), ns, range_),
                                                   cell(goal.y(), ng, range_), cell(goal.z(), ng, range_)};
  double total = 0.0, duration = 0.0;
  std::array<std::pair<const AtlasNode*, double>, 16> corners{};
  int used = 0;
  for (int k = 0; k < 16; ++k) {
    double w = 1.0;
    std::array<int, 4> at{};
    for (int a = 0; a < 4; ++a) {
      const int up = (k >> a) & 1, n = a < 2 ? ns : ng;
      at[a] = std::min(c[a].first + up, n - 1);
      w *= up ? c[a].second : 1.0 - c[a].second;
    }
    if (w <= 0.0) continue;
    const std::size_t i = static_cast<std::size_t>((at[0] * ns + at[1]) * ng * ng + at[2] * ng + at[3]);  // start-major
    if (!nodes_[i].solved()) continue;
    corners[static_cast<std::size_t>(used++)] = {&nodes_[i], w};
    total += w;
    duration += w * nodes_[i].duration_ms;
  }
  if (total < 0.5) return std::nullopt;  // most of the neighbourhood has no plan: no start worth taking
  WarmStart ws;
  ws.duration_ms = static_cast<int>(std::lround(duration / total));
  const int n = basis_size(ws.duration_ms);
  ws.weights = Eigen::VectorXd::Zero(kCables * n);
  for (int k = 0; k < used; ++k)
    ws.weights += (corners[static_cast<std::size_t>(k)].second / total) *
                  resampled_weights(corners[static_cast<std::size_t>(k)].first->weights, n);
  return ws;
}

}  // namespace eyeplant
