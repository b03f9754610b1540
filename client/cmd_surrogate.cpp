// `eyeplant surrogate train | eval`: the NARX surrogate of the plant (002 S11).
#include <spdlog/spdlog.h>

#include <cstdio>

#include "cli_common.hpp"
#include "commands.hpp"
#include "eyeplant/plant/plant_config.hpp"
#include "eyeplant/surrogate/default_surrogate.hpp"
#include "eyeplant/surrogate/narx_file.hpp"
#include "eyeplant/surrogate/recorded_data.hpp"

namespace eyeplant::cli {

namespace {
struct SurrogateCmd {
  std::string out, file, config, recording;
  double samples_ms = 0.0, test_ms = 0.0;
  int hidden = 0;
  unsigned seed = 0;
  bool quick = false;
};

void print_evaluation(const NarxEvaluation& e) {
  static const char* names[6] = {"r_x (rad/2)", "r_y (rad/2)", "r_z (rad/2)",
                                 "w_x (rad/s)", "w_y (rad/s)", "w_z (rad/s)"};
  std::printf("held-out data, %d steps of 3 ms:\n", e.steps);
  std::printf("component      one-step RMSE   R^2       free-run RMSE   R^2\n");
  for (int i = 0; i < 6; ++i)
    std::printf("%-12s %14.3g %9.5f %15.4g %9.5f\n", names[i], e.one_step[i].rmse, e.one_step[i].r2, e.free_run[i].rmse,
                e.free_run[i].r2);
  std::printf("worst region of the range: %s (free-run orientation RMSE %.2f deg over %d steps)\n",
              e.worst_region.c_str(), e.worst_region_rmse_deg, e.worst_region_samples);
}

// Held out for the scores: the last fifth of the recorded time (the last episodes, or the end of a single one).
std::pair<TrainingData, TrainingData> split_recorded(TrainingData all) {
  TrainingData train, test;
  double total = 0.0;
  for (const auto& e : all.episodes) total += e.steps();
  double seen = 0.0;
  for (auto& e : all.episodes) {
    const double from = seen;
    seen += e.steps();
    if (seen <= 0.8 * total) {
      train.episodes.push_back(std::move(e));
    } else if (from >= 0.8 * total) {
      test.episodes.push_back(std::move(e));
    } else {  // cut this one
      const std::size_t k = static_cast<std::size_t>(0.8 * total - from);
      Sequence a, b;
      a.u.assign(e.u.begin(), e.u.begin() + static_cast<std::ptrdiff_t>(k));
      a.x.assign(e.x.begin(), e.x.begin() + static_cast<std::ptrdiff_t>(k) + 1);
      b.u.assign(e.u.begin() + static_cast<std::ptrdiff_t>(k), e.u.end());
      b.x.assign(e.x.begin() + static_cast<std::ptrdiff_t>(k), e.x.end());
      if (a.steps() > 0) train.episodes.push_back(std::move(a));
      if (b.steps() > 0) test.episodes.push_back(std::move(b));
    }
  }
  return {std::move(train), std::move(test)};
}

void train_from_recording(const SurrogateCmd& o, const PlantModel& model, const SurrogateRecipe& recipe) {
  RecordedDataReport rep;
  auto [train, test] = split_recorded(
      training_data_from_recording(o.recording, SurrogateRecipe::default_recipe().data.step_ms, 300, &rep));
  spdlog::info("recording {}: {} rows, {} states, {} episode(s) ({} gap(s)), {:.1f} s to learn from", o.recording,
               rep.rows, rep.states, rep.episodes, rep.gaps, rep.kept_ms * 1e-3);
  if (train.episodes.empty() || test.episodes.empty())
    throw std::runtime_error("the recording is too short to train and score a surrogate");
  NarxTrainingReport report;
  const NarxModel net = train_narx(
      train, recipe.training, plant_hash(model.params()),
      [](const std::string& stage, int ev, double loss) {
        if (ev % 50 == 0) spdlog::info("{}: evaluation {}, loss {:.4g}", stage, ev, loss);
      },
      &report);
  const NarxEvaluation e = evaluate_narx(net, test);
  const std::filesystem::path path =
      o.out.empty() ? default_surrogate_path(model.params()) : std::filesystem::path(o.out);
  save_narx(path, net,
            {{"trained_on", "recording"}, {"recording", o.recording}, {"evaluation", evaluation_to_json(e)}});
  std::printf("trained on the recording in %.1f s (%d one-step samples); written to %s\n", report.seconds,
              report.samples, path.c_str());
  print_evaluation(e);
}

void train(const SurrogateCmd& o) {
  const PlantModel model(plant_params_or_default(o.config));
  SurrogateRecipe recipe = SurrogateRecipe::default_recipe();
  if (o.quick) recipe = SurrogateRecipe::quick_recipe();
  if (o.samples_ms > 0) recipe.data.samples_ms = o.samples_ms;
  if (o.hidden > 0) recipe.training.hidden = o.hidden;
  if (o.seed > 0) recipe.data.seed = recipe.training.seed = o.seed;
  if (!o.recording.empty()) {
    if (o.out.empty())
      throw std::runtime_error(
          "--from-recording needs --out: a robot's surrogate does not replace the plant's cached one");
    return train_from_recording(o, model, recipe);
  }
  const std::filesystem::path path =
      o.out.empty() ? default_surrogate_path(model.params()) : std::filesystem::path(o.out);
  const TrainedSurrogate t = train_surrogate(model, recipe, path, [](const std::string& s) { spdlog::info("{}", s); });
  std::printf("trained in %.1f s (data %.1f s, %d one-step samples; %d runaway episode(s) dropped); written to %s\n",
              t.report.seconds, t.generation_seconds, t.report.samples, t.runaway_episodes, path.c_str());
  print_evaluation(t.evaluation);
}

void eval(const SurrogateCmd& o) {
  const PlantModel model(plant_params_or_default(o.config));
  const NarxModel net = load_narx(o.file, plant_hash(model.params()));
  TrainingDataOptions test = SurrogateRecipe::default_recipe().test;
  if (o.test_ms > 0) test.samples_ms = o.test_ms;
  if (o.seed > 0) test.seed = o.seed;
  print_evaluation(evaluate_narx(net, generate_training_data(model, test)));
}
}  // namespace

void add_surrogate_command(CLI::App& app) {
  auto o = std::make_shared<SurrogateCmd>();
  auto* cmd = app.add_subcommand("surrogate", "Train or evaluate the NARX surrogate of the plant");
  cmd->require_subcommand(1);
  auto* tr = cmd->add_subcommand("train", "Generate pseudo-random plant data and train the surrogate (with progress)");
  tr->add_option("--out", o->out, "model file (default: the plant's cached default, where every command finds it)");
  tr->add_option("--samples-ms", o->samples_ms, "simulated training data in ms (default 420000; the seeds used 2e6)")
      ->check(CLI::Range(21000.0, 1e8));
  tr->add_option("--from-recording", o->recording,
                 "learn the robot instead: a bridge recording (`eyeplant bridge --record`)")
      ->check(CLI::ExistingFile);
  tr->add_flag("--quick", o->quick,
               "a small surrogate trained in seconds (42 s of data, 16 hidden units), for tests and demos");
  tr->add_option("--hidden", o->hidden, "hidden units (default 55)")->check(CLI::Range(1, 256));
  tr->add_option("--seed", o->seed, "seed of the data and the initial weights (default 1)")->check(positive());
  add_config_option(*tr, o->config);
  tr->callback([o] { train(*o); });
  auto* ev = cmd->add_subcommand("eval", "Score a surrogate on held-out plant data (one-step and free-run RMSE, R^2)");
  ev->add_option("file", o->file, "model file")->required()->check(CLI::ExistingFile);
  ev->add_option("--test-ms", o->test_ms, "held-out data in ms (default 147000)")->check(CLI::Range(21000.0, 1e8));
  ev->add_option("--seed", o->seed, "seed of the held-out data (default 1000)")->check(positive());
  add_config_option(*ev, o->config);
  ev->callback([o] { eval(*o); });
}

}  // namespace eyeplant::cli
