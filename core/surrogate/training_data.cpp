#include "eyeplant/surrogate/training_data.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <optional>
#include <random>
#include <stdexcept>
#include <thread>

#include "eyeplant/integrate/rk4.hpp"
#include "eyeplant/pretension/pretension.hpp"
#include "eyeplant/sim/simulation.hpp"

namespace eyeplant {

namespace {
// The seeds' recipe: every motor on its own, uniform levels held for uniform times.
std::vector<Vec6> uniform_levels(const PlantParams& p, const TrainingDataOptions& o, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> level(p.ranges.motor_min, p.ranges.motor_max);
  std::uniform_int_distribution<int> hold(o.hold_min_ms / o.step_ms, o.hold_max_ms / o.step_ms);
  std::vector<Vec6> u(o.episode_ms);
  for (int m = 0; m < kCables; ++m)
    for (int t = 0; t < o.episode_ms;) {
      const double l = level(rng);
      for (int k = hold(rng) * o.step_ms; k > 0 && t < o.episode_ms; --k, ++t) u[t](m) = l;
    }
  return u;
}

// Pretension of random orientations over the goal range, with noise, held for the same random times.
std::vector<Vec6> goal_directed_levels(const PretensionSolver& pre, const TrainingDataOptions& o,
                                       std::mt19937_64& rng) {
  const double range = pre.model().params().ranges.goal_range;
  std::uniform_real_distribution<double> goal(-range, range), noise(-o.goal_noise, o.goal_noise);
  std::uniform_int_distribution<int> hold(o.hold_min_ms / o.step_ms, o.hold_max_ms / o.step_ms);
  std::vector<Vec6> u(o.episode_ms);
  for (int t = 0; t < o.episode_ms;) {
    Vec6 level;
    try {
      level = pre.solve(Vec3(0.0, goal(rng), goal(rng))).u;
    } catch (const PretensionError&) {
      continue;  // an orientation that cannot be held is drawn again
    }
    for (int m = 0; m < kCables; ++m) level(m) = std::max(0.0, level(m) + noise(rng));
    for (int k = hold(rng) * o.step_ms; k > 0 && t < o.episode_ms; --k, ++t) u[t] = level;
  }
  return u;
}
}  // namespace

TrainingData generate_training_data(const PlantModel& model, const TrainingDataOptions& o,
                                    const std::function<void(int, int)>& progress) {
  if (o.step_ms < 1 || o.episode_ms < 10 * o.step_ms || o.episode_ms % o.step_ms != 0)
    throw std::invalid_argument("training data: episode_ms must be a multiple of step_ms and at least 10 steps");
  if (o.hold_min_ms < o.step_ms || o.hold_max_ms < o.hold_min_ms)
    throw std::invalid_argument("training data: hold times must satisfy step_ms <= hold_min_ms <= hold_max_ms");
  if (!(o.samples_ms >= o.episode_ms))
    throw std::invalid_argument("training data: samples_ms must cover at least one episode");
  const auto t0 = std::chrono::steady_clock::now();
  const int episodes = static_cast<int>(std::ceil(o.samples_ms / o.episode_ms));
  std::vector<std::optional<Sequence>> out(episodes);
  std::atomic<int> next{0}, done{0};
  std::mutex progress_mutex;
  auto worker = [&] {
    Rk4Integrator rk4(model);
    const PretensionSolver pretension(model);
    for (int e = next++; e < episodes; e = next++) {
      if (o.cancel && o.cancel->load()) return;
      std::mt19937_64 rng(o.seed * 1000003u + static_cast<unsigned>(e));
      // goal-directed episodes are spread evenly: episode e is one when floor((e + 1) f) > floor(e f)
      const bool directed = std::floor((e + 1) * o.goal_directed) > std::floor(e * o.goal_directed);
      const std::vector<Vec6> u =
          directed ? goal_directed_levels(pretension, o, rng) : uniform_levels(model.params(), o, rng);
      const Trajectory traj = simulate(rk4, PlantState::at_rest(Vec3::Zero()), u);
      if (traj.ok()) {
        Sequence s;
        for (std::size_t k = 0; k < traj.samples.size(); k += o.step_ms) {
          s.x.push_back(stacked(traj.samples[k].r, traj.samples[k].omega));
          if (k < u.size()) s.u.push_back(u[k]);
        }
        out[e] = std::move(s);
      }
      const int d = ++done;
      if (progress) {
        std::lock_guard lock(progress_mutex);
        progress(d, episodes);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int i = 0; i < std::max(1, o.threads); ++i) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (o.cancel && o.cancel->load()) throw TrainingCancelled();
  TrainingData data;
  for (auto& s : out) {
    if (!s) {
      ++data.runaway_episodes;
      continue;
    }
    data.kept_ms += s->steps() * o.step_ms;
    data.episodes.push_back(std::move(*s));
  }
  data.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return data;
}

}  // namespace eyeplant
