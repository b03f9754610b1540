// The NARX surrogate: exact gradients through time, training that learns the plant, the model file.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include "eyeplant/plant/plant_config.hpp"
#include "eyeplant/surrogate/default_surrogate.hpp"
#include "eyeplant/surrogate/evaluation.hpp"
#include "eyeplant/surrogate/narx_file.hpp"
#include "eyeplant/surrogate/physics_check.hpp"
#include "eyeplant/surrogate/rollout.hpp"
#include "eyeplant/surrogate/training.hpp"
#include "plant_helpers.hpp"
#include "surrogate_helpers.hpp"

using namespace eyeplant;

namespace {

NarxModel random_network(int hidden, unsigned seed) {
  NarxModel m;
  m.initialize(hidden, seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(0.5, 2.0), c(-0.3, 0.3);
  for (int i = 0; i < kNarxInputs; ++i) m.in_mean(i) = c(rng), m.in_scale(i) = d(rng);
  for (int i = 0; i < 6; ++i) m.out_scale(i) = 0.1 * d(rng), m.b2(i) = c(rng);
  for (Eigen::Index i = 0; i < m.b1.size(); ++i) m.b1(i) = c(rng);
  return m;
}

// L = sum_t sum_j |x_t^j - target|^2 over a rollout; returns L and fills the workspace's gradients.
double rollout_loss(const NarxModel& m, NarxRollout& r, int steps, bool backward, Eigen::VectorXd* grad) {
  r.forward(m, steps);
  double loss = 0.0;
  if (backward) r.zero_state_gradients(steps);
  for (int t = 1; t <= steps; ++t) {
    const Eigen::MatrixXd e = r.state(t).array() - 0.1 * t;
    loss += e.squaredNorm();
    if (backward) r.state_gradient(t) = 2.0 * e;
  }
  if (backward) r.backward(m, steps, grad);
  return loss;
}
}  // namespace

TEST(NarxRollout, GradientsMatchFiniteDifferences) {
  NarxModel m = random_network(7, 3);
  const int batch = 3, steps = 8;
  NarxRollout r(m.hidden, batch, steps);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (int lag = 0; lag < 3; ++lag) r.history(lag) = Eigen::MatrixXd::NullaryExpr(6, batch, [&] { return d(rng); });
  for (int t = 0; t < steps; ++t) r.command(t) = Eigen::MatrixXd::NullaryExpr(6, batch, [&] { return 2.0 + d(rng); });
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(m.weight_count());
  rollout_loss(m, r, steps, true, &grad);
  std::vector<Eigen::MatrixXd> du;
  for (int t = 0; t < steps; ++t) du.push_back(r.command_gradient(t));
  // weights
  const Eigen::VectorXd theta = m.weights();
  for (Eigen::Index i = 0; i < theta.size(); i += 7) {
    const double h = 1e-6;
    Eigen::VectorXd tp = theta, tm = theta;
    tp(i) += h;
    tm(i) -= h;
    m.set_weights(tp);
    const double fp = rollout_loss(m, r, steps, false, nullptr);
    m.set_weights(tm);
    const double fm = rollout_loss(m, r, steps, false, nullptr);
    EXPECT_NEAR(grad(i), (fp - fm) / (2 * h), 1e-6 * (1.0 + std::abs(grad(i)))) << "weight " << i;
  }
  m.set_weights(theta);
  // commands
  for (int t = 0; t < steps; t += 3)
    for (int c = 0; c < 6; c += 2) {
      const double h = 1e-6, u0 = r.command(t)(c, 1);
      r.command(t)(c, 1) = u0 + h;
      const double fp = rollout_loss(m, r, steps, false, nullptr);
      r.command(t)(c, 1) = u0 - h;
      const double fm = rollout_loss(m, r, steps, false, nullptr);
      r.command(t)(c, 1) = u0;
      EXPECT_NEAR(du[t](c, 1), (fp - fm) / (2 * h), 1e-6 * (1.0 + std::abs(du[t](c, 1)))) << "t " << t << " c " << c;
    }
}

TEST(NarxRollout, OneStepMatchesPredict) {
  const NarxModel m = random_network(9, 4);
  NarxRollout r(m.hidden, 1, 1);
  Vec6 x0 = Vec6::Constant(0.1), x1 = Vec6::Constant(-0.2), x2 = Vec6::Constant(0.05), u = Vec6::Constant(2.0);
  r.history(0).col(0) = x0;
  r.history(1).col(0) = x1;
  r.history(2).col(0) = x2;
  r.command(0).col(0) = u;
  r.forward(m, 1);
  EXPECT_LT((Vec6(r.state(1).col(0)) - m.predict(x0, x1, x2, u)).norm(), 1e-14);
}

TEST(TrainingData, IsReproducibleAndOnTheThreeMillisecondGrid) {
  TrainingDataOptions o;
  o.samples_ms = 4.2e4;
  o.episode_ms = 21000;
  const TrainingData a = generate_training_data(test::default_model(), o),
                     b = generate_training_data(test::default_model(), o);
  ASSERT_EQ(a.episodes.size(), 2u);
  EXPECT_EQ(a.runaway_episodes, 0);
  EXPECT_EQ(a.episodes[1].x.back(), b.episodes[1].x.back());
  EXPECT_EQ(a.episodes[0].steps(), 7000);
  EXPECT_EQ(static_cast<int>(a.episodes[0].x.size()), 7001);
  // levels within [0, 3] rad, each held for at least 30 ms (10 steps)
  const auto& u = a.episodes[0].u;
  int run = 1, shortest = 1 << 30;
  for (std::size_t k = 1; k < u.size(); ++k) {
    EXPECT_GE(u[k].minCoeff(), 0.0);
    EXPECT_LE(u[k].maxCoeff(), 3.0);
    if (u[k](MR) == u[k - 1](MR))
      ++run;
    else
      shortest = std::min(shortest, run), run = 1;
  }
  EXPECT_GE(shortest, 10);
}

TEST(TrainingData, RunawayEpisodesAreDroppedAndCounted) {
  PlantParams p = default_plant_params();
  p.spindle_radius = 0.015;  // PHYSICS.md: the eye runs away nasally
  const PlantModel wide(p);
  TrainingDataOptions o;
  o.samples_ms = 2.1e5;
  const TrainingData d = generate_training_data(wide, o);
  EXPECT_GT(d.runaway_episodes, 0);
  EXPECT_GT(d.episodes.size(), 0u);
  EXPECT_EQ(static_cast<int>(d.episodes.size()) + d.runaway_episodes, 10);
  for (const Sequence& s : d.episodes)
    for (const Vec6& x : s.x) EXPECT_LT(2.0 * std::atan(x.head<3>().norm()) * kDegPerRad, p.ranges.runaway_angle_deg);
}

TEST(NarxTraining, LearnsThePlantBetterThanPersistence) {
  const NarxModel& net = test::small_surrogate(test::default_model());
  TrainingDataOptions t;
  t.samples_ms = 2.1e4;
  t.seed = 77;  // held out
  const TrainingData test = generate_training_data(test::default_model(), t);
  const NarxEvaluation ev = evaluate_narx(net, test);
  // free-run fit of the orientation on unseen data
  EXPECT_GT(ev.free_run[1].r2, 0.9);
  EXPECT_GT(ev.free_run[2].r2, 0.9);
  EXPECT_FALSE(ev.worst_region.empty());
  // one step ahead it beats "the state stays where it is"
  double persistence = 0.0, narx = 0.0;
  const Sequence& s = test.episodes[0];
  for (int k = 2; k < s.steps(); ++k) {
    persistence += (s.x[k + 1] - s.x[k]).cwiseQuotient(net.out_scale).squaredNorm();
    narx +=
        (s.x[k + 1] - net.predict(s.x[k], s.x[k - 1], s.x[k - 2], s.u[k])).cwiseQuotient(net.out_scale).squaredNorm();
  }
  EXPECT_LT(narx, 0.05 * persistence);
  EXPECT_EQ(net.weight_count(), 24 * 20 + 20 + 20 * 6 + 6);
}

TEST(NarxModel, DefaultSizeHasTheSeedsWeightCount) {
  NarxModel m;
  m.initialize(55, 1);
  EXPECT_EQ(m.weight_count(), 1711);  // 002 S11
}

TEST(NarxFile, RoundTripsAndRefusesOtherPlantsAndCorruptFiles) {
  const NarxModel& net = test::small_surrogate(test::default_model());
  const std::string path = ::testing::TempDir() + "/eyeplant_narx.json";
  save_narx(path, net, {{"note", "test"}});
  nlohmann::json info;
  const NarxModel back = load_narx(path, plant_hash(test::default_model().params()), &info);
  EXPECT_EQ(back.weights(), net.weights());
  EXPECT_EQ(info["note"], "test");
  const Vec6 x = Vec6::Constant(0.01), u = Vec6::Constant(2.0);
  EXPECT_EQ(back.predict(x, x, x, u), net.predict(x, x, x, u));
  try {
    load_narx(path, "0123456789abcdef");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("trained on another plant"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "{\"format\": \"eyeplant-narx/1\", \"weights\": [1, 2";
  try {
    load_narx(path, plant_hash(test::default_model().params()));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("corrupt"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_narx(::testing::TempDir() + "/missing.json", ""), std::runtime_error);
}

namespace {
// A recipe that trains in about a second: one episode, four hidden units, a few evaluations.
SurrogateRecipe tiny_recipe(const std::string& name) {
  SurrogateRecipe r = SurrogateRecipe::quick_recipe();
  r.name = name;
  r.data.samples_ms = 21000;
  r.test.samples_ms = 21000;
  r.training.hidden = 4;
  r.training.one_step_evaluations = 5;
  r.training.free_run_evaluations = 0;
  return r;
}

std::string trained_and_logged(const SurrogateRecipe& recipe, NarxModel* out = nullptr) {
  std::string log;
  NarxModel m = load_or_train_surrogate(
      test::default_model(), {}, [&](const std::string& s) { log += s + "\n"; }, recipe);
  if (out) *out = std::move(m);
  return log;
}

std::size_t files_beside(const std::filesystem::path& cached, const std::string& infix) {
  std::size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(cached.parent_path()))
    n += e.path().filename().string().rfind(cached.filename().string() + infix, 0) == 0;
  return n;
}
}  // namespace

// Issue 35: a cached surrogate altered into other valid JSON loaded without a word. Each cached file carries a
// checksum (of format, plant hash, recipe, weights and info): one that fails it, or is truncated, is moved aside
// with a warning and trained again; a file the user names is refused with the sentence.
TEST(NarxFile, ACorruptedCachedSurrogateIsMovedAsideAndRetrainedNeverLoaded) {
  const SurrogateRecipe recipe = tiny_recipe("checksum-test");
  const std::filesystem::path cached = cached_surrogate_path(test::default_model().params(), recipe);
  std::filesystem::remove_all(cached.parent_path());  // this plant's cache of earlier runs
  NarxModel trained;
  ASSERT_NE(trained_and_logged(recipe, &trained).find("training the checksum-test one"), std::string::npos);
  NarxModel loaded;
  EXPECT_EQ(trained_and_logged(recipe, &loaded), "");  // sound: loaded, not trained
  EXPECT_EQ(loaded.weights(), trained.weights());

  // other valid JSON: one weight changed
  nlohmann::json j = nlohmann::json::parse(std::ifstream(cached));
  EXPECT_EQ(j.at("recipe"), "checksum-test-r1");
  j["weights"][0] = j["weights"][0].get<double>() + 0.5;
  std::ofstream(cached) << j.dump();
  NarxModel again;
  std::string log = trained_and_logged(recipe, &again);
  EXPECT_NE(log.find("warning: the surrogate file '" + cached.string() + "' is corrupt: its checksum does not match"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("moved aside to " + cached.string() + ".bad-"), std::string::npos) << log;
  EXPECT_NE(log.find("training the checksum-test one"), std::string::npos) << log;
  EXPECT_EQ(again.weights(), trained.weights());  // retrained (the same seed), never the altered weights
  EXPECT_EQ(files_beside(cached, ".bad-"), 1u);

  // the user's own file, altered the same way: refused with the sentence
  const std::string named = ::testing::TempDir() + "/eyeplant_altered_narx.json";
  std::ofstream(named) << j.dump();
  try {
    load_or_train_surrogate(test::default_model(), named, {}, recipe);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("its checksum does not match its content"), std::string::npos) << e.what();
  }

  // truncated, then garbage: trained again instead of stopping
  for (const std::string& bad : {j.dump().substr(0, 100), std::string("\x01\x02 not json")}) {
    std::ofstream(cached) << bad;
    log = trained_and_logged(recipe);
    EXPECT_NE(log.find("is corrupt"), std::string::npos) << log;
    EXPECT_NE(log.find("training the checksum-test one"), std::string::npos) << log;
  }
  EXPECT_EQ(files_beside(cached, ".bad-"), 3u);
  EXPECT_EQ(trained_and_logged(recipe), "");
}

// Issue 35: SIGTERM during a training waited for its end (79 s). The cancel flag stops the data generation and the
// fit within an evaluation, with TrainingCancelled, and nothing is cached.
TEST(NarxTraining, ACancelFlagStopsATrainingPromptly) {
  std::atomic<bool> cancel{false};
  SurrogateRecipe recipe = SurrogateRecipe::default_recipe();
  recipe.name = "cancel-test";
  recipe.data.cancel = recipe.test.cancel = recipe.training.cancel = &cancel;
  const std::filesystem::path cached = cached_surrogate_path(test::default_model().params(), recipe);
  std::filesystem::remove(cached);
  std::thread stop([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    cancel = true;
  });
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_THROW(load_or_train_surrogate(test::default_model(), {}, {}, recipe), TrainingCancelled);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  stop.join();
  EXPECT_LT(s, 5.0);  // the default recipe trains for a minute or more
  EXPECT_FALSE(std::filesystem::exists(cached));
  // and in the fit: data of one episode, the flag set during the one-step fit
  TrainingData data = generate_training_data(test::default_model(), tiny_recipe("x").data);
  NarxTrainingOptions o;
  o.one_step_evaluations = 100000;
  o.cancel = &cancel;
  cancel = false;
  std::thread later([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    cancel = true;
  });
  EXPECT_THROW(train_narx(data, o, "h"), TrainingCancelled);
  later.join();
}

// Issue 35: a surrogate file altered into other valid JSON (weights x3, 40 signs flipped, an output scale of 0)
// planned with errors of 0.6-7.6 deg under status ok. A checksum catches a cached file altered after it was
// written; a file that is whole and wrong (here written with a checksum of its own, and its original scores) is
// caught by its free run against the physics, held to the error the file claims: the user's file is refused with
// the sentence, a cached one moved aside and trained again. The sound file passes.
TEST(SurrogateCheck, AWholeButWrongSurrogateIsRefusedAndASoundOnePasses) {
  SurrogateRecipe recipe = SurrogateRecipe::quick_recipe();
  recipe.name = "physics-check-test";
  const std::filesystem::path cached = cached_surrogate_path(test::default_model().params(), recipe);
  std::filesystem::remove_all(cached.parent_path());
  const std::string sound = ::testing::TempDir() + "/eyeplant_sound_narx.json";
  const TrainedSurrogate trained = train_surrogate(test::default_model(), recipe, sound);
  nlohmann::json info;
  const NarxModel loaded = load_narx(sound, "", &info);
  const PhysicsCheck ok = check_against_physics(test::default_model(), loaded, trained.evaluation.free_run_rms_deg);
  std::printf(
      "sound quick surrogate: free run %.3f deg RMS on the check's 21 s (bound %.3f), %.3f deg on its own test\n",
      ok.free_run_rms_deg, ok.bound_deg, trained.evaluation.free_run_rms_deg);
  EXPECT_TRUE(ok.passed());
  EXPECT_NEAR(ok.simulated_ms, 21000.0, 3.0);
  EXPECT_NO_THROW(load_or_train_surrogate(test::default_model(), sound));

  const auto altered = [&](const std::function<void(NarxModel&)>& change) {
    NarxModel m = loaded;
    change(m);
    return m;
  };
  const std::vector<std::pair<std::string, NarxModel>> wrong = {
      {"weights x3", altered([](NarxModel& m) { m.set_weights(3.0 * m.weights()); })},
      {"40 signs flipped", altered([](NarxModel& m) {
         Eigen::VectorXd w = m.weights();
         for (int i = 0; i < 40; ++i) w(i * (w.size() / 40)) = -w(i * (w.size() / 40));
         m.set_weights(w);
       })},
      {"output scale 0", altered([](NarxModel& m) { m.out_scale.setZero(); })},
  };
  for (const auto& [what, m] : wrong) {
    const std::string named = ::testing::TempDir() + "/eyeplant_wrong_narx.json";
    save_narx(named, m, info);  // whole, with a checksum of its own and the sound file's scores
    try {
      load_or_train_surrogate(test::default_model(), named);
      ADD_FAILURE() << what << ": planned with";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("does not model this plant: its free run is"), std::string::npos)
          << what << ": " << e.what();
    }
    std::filesystem::create_directories(cached.parent_path());
    save_narx(cached, m, info, recipe.name + "-" + recipe.version);  // as a cached file of the recipe
    std::string log;
    const NarxModel again = load_or_train_surrogate(
        test::default_model(), {}, [&](const std::string& s) { log += s + "\n"; }, recipe);
    EXPECT_NE(log.find("does not model this plant"), std::string::npos) << what << ": " << log;
    EXPECT_NE(log.find("training the physics-check-test one"), std::string::npos) << what << ": " << log;
    EXPECT_FALSE(again.weights() == m.weights() && again.out_scale == m.out_scale) << what << ": the wrong file served";
  }
}
