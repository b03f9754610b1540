#include "eyeplant/surrogate/training.hpp"

#include <nlopt.h>

#include <chrono>
#include <random>
#include <stdexcept>
#include <thread>

#include "eyeplant/surrogate/rollout.hpp"

namespace eyeplant {

namespace {
// A batch of rollouts: each column starts from a true history at (episode, k) and runs `steps` steps
// on the true commands; the loss compares x_{k+1..k+steps} with the data.
struct Chunk {
  std::vector<std::pair<int, int>> starts;  // (episode, k), k >= 2
  NarxRollout rollout;
  Eigen::VectorXd grad;
  double loss = 0.0;
  Chunk(std::vector<std::pair<int, int>> s, int hidden, int steps)
      : starts(std::move(s)), rollout(hidden, static_cast<int>(starts.size()), steps) {}
};

struct Objective {
  const TrainingData* data;
  NarxModel* model;
  std::vector<Chunk>* chunks;
  int steps;
  Vec6 scale;  // per-component unit of the loss
  double count;
  std::string stage;
  const TrainingProgress* progress;
  const std::atomic<bool>* cancel = nullptr;
  nlopt_opt opt = nullptr;
  bool cancelled = false;
  int evaluations = 0;
  double last = 0.0;
};

void load_chunk(Chunk& c, const TrainingData& data, int steps) {
  for (std::size_t j = 0; j < c.starts.size(); ++j) {
    const auto [e, k] = c.starts[j];
    const Sequence& s = data.episodes[e];
    for (int lag = 0; lag < kNarxLags; ++lag) c.rollout.history(lag).col(j) = s.x[k - lag];
    for (int t = 0; t < steps; ++t) c.rollout.command(t).col(j) = s.u[k + t];
  }
}

void evaluate_chunk(Chunk& c, const Objective& o) {
  const int steps = o.steps;
  NarxRollout& r = c.rollout;
  r.forward(*o.model, steps);
  r.zero_state_gradients(steps);
  c.loss = 0.0;
  const Vec6 w = o.scale.cwiseInverse().cwiseAbs2();
  for (int t = 1; t <= steps; ++t) {
    Eigen::MatrixXd& g = r.state_gradient(t);
    for (std::size_t j = 0; j < c.starts.size(); ++j) {
      const auto [e, k] = c.starts[j];
      const Vec6 err = r.state(t).col(j) - o.data->episodes[e].x[k + t];
      c.loss += err.cwiseAbs2().dot(w);
      g.col(j) = (2.0 / o.count) * err.cwiseProduct(w);
    }
  }
  c.loss /= o.count;
  c.grad.setZero(o.model->weight_count());
  r.backward(*o.model, steps, &c.grad);
}

double nlopt_objective(unsigned n, const double* theta, double* grad, void* data) {
  Objective& o = *static_cast<Objective*>(data);
  if (o.cancel && o.cancel->load()) {  // checked once per evaluation (tens of ms): fit() throws once NLopt stops
    o.cancelled = true;
    nlopt_force_stop(o.opt);
    return o.last;
  }
  o.model->set_weights(Eigen::Map<const Eigen::VectorXd>(theta, n));
  std::vector<std::thread> pool;
  for (std::size_t i = 1; i < o.chunks->size(); ++i) pool.emplace_back([&o, i] { evaluate_chunk((*o.chunks)[i], o); });
  evaluate_chunk((*o.chunks)[0], o);
  for (auto& t : pool) t.join();
  double loss = 0.0;
  Eigen::Map<Eigen::VectorXd> g(grad, n);
  if (grad) g.setZero();
  for (const Chunk& c : *o.chunks) {
    loss += c.loss;
    if (grad) g += c.grad;
  }
  ++o.evaluations;
  o.last = loss;
  if (*o.progress && (o.evaluations % 50 == 0 || o.evaluations == 1)) (*o.progress)(o.stage, o.evaluations, loss);
  return loss;
}

double fit(NarxModel& model, const TrainingData& data, std::vector<std::pair<int, int>> starts, int steps,
           const Vec6& scale, int evaluations, int threads, const std::string& stage, const TrainingProgress& progress,
           const std::atomic<bool>* cancel) {
  std::vector<Chunk> chunks;
  const std::size_t per = (starts.size() + threads - 1) / threads;
  for (std::size_t i = 0; i < starts.size(); i += per)
    chunks.emplace_back(
        std::vector<std::pair<int, int>>(starts.begin() + i, starts.begin() + std::min(starts.size(), i + per)),
        model.hidden, steps);
  for (Chunk& c : chunks) load_chunk(c, data, steps);
  Objective o{&data, &model, &chunks, steps, scale, 6.0 * static_cast<double>(starts.size()) * steps, stage, &progress};
  Eigen::VectorXd theta = model.weights();
  nlopt_opt opt = nlopt_create(NLOPT_LD_LBFGS, static_cast<unsigned>(theta.size()));
  o.cancel = cancel;
  o.opt = opt;
  nlopt_set_min_objective(opt, nlopt_objective, &o);
  nlopt_set_maxeval(opt, evaluations);
  nlopt_set_ftol_rel(opt, 1e-10);
  nlopt_set_vector_storage(opt, 20);
  double f = 0.0;
  const nlopt_result status = nlopt_optimize(opt, theta.data(), &f);
  nlopt_destroy(opt);
  if (o.cancelled) throw TrainingCancelled();  // L-BFGS may call the stop a FAILURE when it comes in a line search
  // ROUNDOFF_LIMITED and MAXEVAL_REACHED keep the best point found: it is the result.
  if (status < 0 && status != NLOPT_ROUNDOFF_LIMITED)
    throw std::runtime_error("NARX training (" + stage + "): NLopt failed (" + nlopt_result_to_string(status) + ")");
  model.set_weights(theta);
  return f;
}
}  // namespace

void set_normalization(NarxModel& m, const TrainingData& data) {
  Eigen::Matrix<double, kNarxInputs, 1> s1 = Eigen::Matrix<double, kNarxInputs, 1>::Zero(), s2 = s1;
  Vec6 d1 = Vec6::Zero(), d2 = Vec6::Zero(), x1 = Vec6::Zero(), x2 = Vec6::Zero();
  double n = 0.0;
  for (const Sequence& s : data.episodes)
    for (int k = 2; k < s.steps(); ++k) {
      Eigen::Matrix<double, kNarxInputs, 1> z;
      z << s.x[k], s.x[k - 1], s.x[k - 2], s.u[k];
      s1 += z;
      s2 += z.cwiseAbs2();
      const Vec6 d = s.x[k + 1] - s.x[k];
      d1 += d;
      d2 += d.cwiseAbs2();
      x1 += s.x[k];
      x2 += s.x[k].cwiseAbs2();
      n += 1.0;
    }
  if (n < 2.0) throw std::invalid_argument("NARX training: too little data");
  auto spread = [n](const auto& a, const auto& b) {
    return ((b / n - (a / n).cwiseAbs2()).cwiseMax(1e-24)).cwiseSqrt().eval();
  };
  m.in_mean = s1 / n;
  m.in_scale = spread(s1, s2);
  m.out_scale = spread(d1, d2);
  m.state_scale = spread(x1, x2);
}

NarxModel train_narx(const TrainingData& data, const NarxTrainingOptions& o, const std::string& plant_hash,
                     const TrainingProgress& progress, NarxTrainingReport* report) {
  const auto t0 = std::chrono::steady_clock::now();
  if (data.episodes.empty()) throw std::invalid_argument("NARX training: no episode survived the range check");
  NarxModel m;
  m.plant_hash = plant_hash;
  m.initialize(o.hidden, o.seed);
  set_normalization(m, data);
  // Stage 1: every step of every episode, one step ahead from the true history.
  std::vector<std::pair<int, int>> all;
  for (int e = 0; e < static_cast<int>(data.episodes.size()); ++e)
    for (int k = 2; k < data.episodes[e].steps(); ++k) all.emplace_back(e, k);
  NarxTrainingReport rep;
  rep.samples = static_cast<int>(all.size());
  rep.one_step_loss =
      fit(m, data, all, 1, m.out_scale, o.one_step_evaluations, o.threads, "one-step", progress, o.cancel);
  // Stage 2: windows of window_steps on the network's own predictions, errors in units of the state's spread.
  if (o.free_run_evaluations > 0) {
    std::mt19937 rng(o.seed + 17u);
    std::vector<std::pair<int, int>> windows;
    std::uniform_int_distribution<int> ep(0, static_cast<int>(data.episodes.size()) - 1);
    for (int i = 0; i < o.windows; ++i) {
      const int e = ep(rng);
      const int last = data.episodes[e].steps() - o.window_steps;
      if (last < 2) continue;
      windows.emplace_back(e, std::uniform_int_distribution<int>(2, last)(rng));
    }
    if (!windows.empty())
      rep.free_run_loss = fit(m, data, windows, o.window_steps, m.state_scale, o.free_run_evaluations, o.threads,
                              "free-run", progress, o.cancel);
  }
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (report) *report = rep;
  return m;
}

}  // namespace eyeplant
