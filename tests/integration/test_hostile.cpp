// What a hostile client finds (issue 20), tried for real: participants of their own that write the wire's types
// with any numbers and any headers. No reply with status ok holds a number that is not finite or a state beyond
// the range; a session answers only the participant that opened it; no client makes a worker wait or holds
// another client's requests back; every client is bounded; a seeded fuzz of every field is answered throughout.
#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <set>
#include <thread>

#include "eyeplant/plant/plant_ranges.hpp"
#include "raw_participant.hpp"
#include "request_fuzzer.hpp"
#include "service_env.hpp"

using namespace eyeplant;
using eyeplant::test::Process;
using wire::ReplyStatus;

namespace {
using Env = test::ServiceEnv;

double now_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Every number of a successful reply is finite and every state within the range.
void expect_sound(const wire::StepAnswer& a, const std::string& what) {
  if (a.status != ReplyStatus::Ok) return;
  for (const Sample& x : a.states) {
    ASSERT_TRUE(x.r.allFinite() && x.omega.allFinite() && x.tension.allFinite()) << what;
    ASSERT_LE(rotation_from_primary_deg(x.r), default_plant_params().ranges.runaway_angle_deg) << what;
  }
}

void expect_sound(const wire::PlanReplyMsg& m, const std::string& what) {
  if (m.status != eyeplant_interfaces_srv_dds__STATUS_OK) return;
  for (uint32_t i = 0; i < m.commands._length; ++i)
    for (double u : m.commands._buffer[i].u) ASSERT_TRUE(std::isfinite(u)) << what;
  for (uint32_t i = 0; i < m.trajectory._length; ++i) {
    const auto& s = m.trajectory._buffer[i];
    const Vec3 r(s.r[0], s.r[1], s.r[2]);
    ASSERT_TRUE(r.allFinite() && std::isfinite(s.w[0]) && std::isfinite(s.w[1]) && std::isfinite(s.w[2])) << what;
    ASSERT_LE(rotation_from_primary_deg(r), default_plant_params().ranges.runaway_angle_deg) << what;
  }
  ASSERT_TRUE(std::isfinite(m.costs.total) && std::isfinite(m.final_error_deg)) << what;
}

// The round trip of one good linear plan from a well-behaved client, ms.
// A delay that means a client was held back by another (a blocked writer waits 1 s); the bench
// (eyeplant_bench_hostile) prints the actual figures.
constexpr double kHeldBackMs = 750.0;

double good_plan_ms(client::RemoteClient& c) {
  PlanRequest r;
  r.goal = rvec_from_az_el_deg(10.0, 5.0);
  r.durations_ms = {70};
  Saccade got;
  const double t0 = now_ms();
  c.plan_all({r}, "linear", 1, [&](const client::RemotePlan& p) { got = p.saccade; });
  const double ms = now_ms() - t0;
  EXPECT_TRUE(got.ok()) << got.message;
  return ms;
}

wire::StepRequestMsg step_msg(std::uint64_t client, std::int64_t seq, std::uint64_t session, bool surrogate,
                              const Vec3& initial, std::vector<wire::MotorMsg>& commands) {
  wire::StepRequestMsg m{};
  m.header = {client, seq};
  m.session = session;
  m.surrogate = surrogate;
  m.initial_rvec = {initial.x(), initial.y(), initial.z()};
  m.commands = {static_cast<uint32_t>(commands.size()), static_cast<uint32_t>(commands.size()), commands.data(), false};
  return m;
}

// A number of /proc/PID/status ("VmRSS:" in kB, "Threads:").
std::size_t proc_status(pid_t pid, const std::string& field) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  while (in >> key)
    if (key == field) {
      std::size_t n = 0;
      in >> n;
      return n;
    }
  return 0;
}

std::size_t rss_kb(pid_t pid) { return proc_status(pid, "VmRSS:"); }

// Issue 35's nine plant variants, {"cable_stiffness_N": 30.11} .. 30.99: nine surrogates to train.
std::string variant(int i) { return "{\"cable_stiffness_N\": 30." + std::to_string(11 * i) + "}"; }

// One narx plan on each of the nine variants from one participant, every reply's status by sequence number.
std::map<std::int64_t, std::pair<int, std::string>> nine_plant_plans(test::RawParticipant& raw, std::uint64_t client) {
  for (int i = 1; i <= 9; ++i) {
    PlanRequest r;
    r.goal = rvec_from_az_el_deg(-16.0 + 4.0 * i, 4.0);
    r.durations_ms = {90};
    wire::PlanRequestOut out = wire::plan_request_msg({{client, i}, "narx", r, {}, {}});
    wire::copy_string(out.msg.plant, variant(i));
    raw.write(out.msg);
  }
  std::map<std::int64_t, std::pair<int, std::string>> got;
  raw.take_plan_replies(
      client,
      [&](const wire::PlanReplyMsg& m) {
        got[m.header.sequence_number] = {m.status, wire::read_string(m.message)};
        return got.size() == 9;
      },
      std::chrono::seconds(240));
  return got;
}

// The server's threads, sampled every 10 ms while it lives.
struct ThreadWatch {
  explicit ThreadWatch(pid_t pid)
      : t([this, pid] {
          while (!done) {
            most = std::max(most.load(), proc_status(pid, "Threads:"));
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
          }
        }) {}
  ~ThreadWatch() {
    done = true;
    t.join();
  }
  std::atomic<bool> done{false};
  std::atomic<std::size_t> most{0};
  std::thread t;
};
}  // namespace

TEST(Hostile, AbsurdNumbersAreRefusedAndNeverComeBackAsSuccess) {
  const Env env("hostile_numbers", 141);
  auto srv = env.server("s1");
  client::RemoteClient c(env.remote());
  c.wait_for_servers();
  // 020's sequence: a command of 1e9 (and -6.9) from an off-centre start
  const Vec3 start(0.0, -0.013926197555301612, 0.17319974391490844);
  Vec6 absurd;
  absurd << 2.0002, -6.8910, 2.0007, 1.9487, 1.9886, 1e9;
  wire::StepAnswer a = c.step("s1", 0, false, start, {absurd});
  EXPECT_EQ(a.status, ReplyStatus::InvalidRequest) << a.message;
  EXPECT_NE(a.message.find("lies outside the accepted -8 .. 11 rad"), std::string::npos) << a.message;
  Vec6 fine;
  fine << 2.0, 2.0, 2.0, 2.0, 2.0, 2.0;
  const wire::StepAnswer open = c.step("s1", 0, false, start, {fine});
  ASSERT_EQ(open.status, ReplyStatus::Ok) << open.message;
  Vec6 big, bigger;
  big << 7.1092, 1.3340, 1.9940, 1.9092, 1.9590, 2.0198;
  bigger << 2.0041, 1e9, 1.9755, 1.9174, 1.9856, 2.0150;
  a = c.step("s1", open.session, false, Vec3::Zero(), {big, bigger});
  EXPECT_EQ(a.status, ReplyStatus::InvalidRequest) << a.message;
  const wire::StepAnswer after = c.step("s1", open.session, false, Vec3::Zero(), {fine});
  ASSERT_EQ(after.status, ReplyStatus::Ok);
  EXPECT_EQ(after.states.front().r, open.states.back().r);  // the refused request stepped nothing
  // the surrogate's path checks the same range
  a = c.step("s1", 0, true, Vec3::Zero(), std::vector<Vec6>(20, Vec6::Constant(12.0)));
  EXPECT_EQ(a.status, ReplyStatus::InvalidRequest) << a.message;
  a = c.step("s1", 0, true, Vec3::Zero(), std::vector<Vec6>(20, Vec6::Constant(-10.0)));
  EXPECT_EQ(a.status, ReplyStatus::InvalidRequest) << a.message;
  // 020's +-10 rad on the surrogate, within the accepted commands: what it makes of them is never ok beyond the range
  Vec6 pull = Vec6::Constant(2.0);
  pull(MR) = 10.0;
  pull(LR) = -7.0;
  a = c.step("s1", 0, true, Vec3::Zero(), std::vector<Vec6>(200, pull));
  expect_sound(a, "+-10 rad on the surrogate");
  std::mt19937 rng(20);
  std::uniform_real_distribution<double> u(-8.0, 11.0);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Vec6> cmds(300);
    for (Vec6& x : cmds)
      for (int m = 0; m < 6; ++m) x(m) = u(rng);
    const wire::StepAnswer r = c.step("s1", 0, trial % 2 == 0, Vec3::Zero(), cmds);
    expect_sound(r, "trial " + std::to_string(trial));
    if (r.status == ReplyStatus::OutOfRange) {
      EXPECT_NE(r.message.find("range"), std::string::npos) << r.message;
    }
  }
  EXPECT_TRUE(srv->running());
}

TEST(Hostile, AForgedClientIdDoesNotReachAnotherParticipantsSession) {
  const Env env("hostile_forgery", 142);
  auto srv = env.server("s1");
  client::RemoteClient owner(env.remote());
  owner.wait_for_servers();
  const wire::StepAnswer open = owner.step("s1", 0, false, Vec3::Zero(), std::vector<Vec6>(10, Vec6::Constant(2.0)));
  ASSERT_EQ(open.status, ReplyStatus::Ok) << open.message;
  test::RawParticipant intruder(env.domain, EYEPLANT_DDS_CONFIG, "s1");
  intruder.wait_matched();
  std::vector<wire::MotorMsg> push(50, wire::motor_msg((Vec6() << 2, 0.5, 2, 3.5, 2, 2).finished()));
  // the owner's own client id and session, in a header the intruder writes
  intruder.write(step_msg(owner.client_id(), 999999, open.session, false, Vec3::Zero(), push));
  const std::optional<wire::StepAnswer> got = intruder.step_reply(owner.client_id(), 999999, std::chrono::seconds(10));
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->status, ReplyStatus::UnknownSession) << got->message;
  EXPECT_TRUE(got->states.empty());
  const wire::StepAnswer next = owner.step("s1", open.session, false, Vec3::Zero(), {Vec6::Constant(2.0)});
  ASSERT_EQ(next.status, ReplyStatus::Ok);
  EXPECT_EQ(next.states.front().r, open.states.back().r);  // untouched
  EXPECT_EQ(next.states.front().t_ms, 10.0);
}

TEST(Hostile, NoClientHoldsAnotherBack) {
  const Env env("hostile_stall", 143);
  auto srv = env.server("s1");
  client::RemoteClient good(env.remote());
  good.wait_for_servers();
  double base = 1e9;
  for (int i = 0; i < 3; ++i) base = std::min(base, good_plan_ms(good));

  // a participant with no reply reader: 4 invalid plans and 16 good ones whose replies can never be delivered
  {
    test::RawParticipant readerless(env.domain, EYEPLANT_DDS_CONFIG, "s1", false);
    readerless.wait_matched();
    for (int i = 0; i < 20; ++i) {
      PlanRequest r;
      r.goal = i < 4 ? Vec3(0.0, NAN, 0.0) : rvec_from_az_el_deg(-20.0 + 2.0 * i, 8.0);
      readerless.write(wire::plan_request_msg({{77u, i + 1}, "narx", r, {}, {}}).msg);
    }
    const double delayed = good_plan_ms(good);
    std::printf("good plan: %.1f ms alone, %.1f ms beside a reader-less participant's 20 requests\n", base, delayed);
    // what this catches is a reply writer that blocks on a full history for its reliability's 1 s (measured:
    // 1991 ms before the outbox); well below that, a loaded 2-core machine adds a few hundred ms
    EXPECT_LT(delayed - base, kHeldBackMs);
  }

  // a client killed with 16 requests queued
  const std::string goals = test::goals_file(env.dir, 400, 3), out = env.dir + "/out";
  {
    Process batch(env.client({"batch", "--goals", goals, "--out", out, "--planner", "narx", "--in-flight", "16"}),
                  env.dir + "/batch.log");
    ASSERT_TRUE(test::eventually(
        [&] {
          return std::filesystem::exists(out + "/saccades.csv") &&
                 std::filesystem::file_size(out + "/saccades.csv") > 300;
        },
        std::chrono::seconds(60)))
        << batch.output();
    batch.signal(SIGKILL);
    batch.wait(std::chrono::seconds(5));
  }
  const double after_kill = good_plan_ms(good);
  std::printf("good plan: %.1f ms right after a client was killed with 16 requests queued\n", after_kill);
  EXPECT_LT(after_kill - base, kHeldBackMs);
  EXPECT_TRUE(srv->running());
}

TEST(Hostile, EveryClientIsBoundedAndToldSo) {
  const Env env("hostile_limits", 144);
  auto srv = env.server("s1", 1, {"--sessions-per-client", "3", "--queued-per-client", "4"});
  client::RemoteClient c(env.remote());
  c.wait_for_servers();
  for (int i = 0; i < 3; ++i)
    ASSERT_EQ(c.step("s1", 0, false, Vec3::Zero(), {Vec6::Constant(2.0)}).status, ReplyStatus::Ok);
  const wire::StepAnswer fourth = c.step("s1", 0, false, Vec3::Zero(), {Vec6::Constant(2.0)});
  EXPECT_EQ(fourth.status, ReplyStatus::OverLimit);
  EXPECT_NE(fourth.message.find("holds 3 open sessions, the most a client may"), std::string::npos) << fourth.message;

  test::RawParticipant flood(env.domain, EYEPLANT_DDS_CONFIG, "s1");
  flood.wait_matched();
  for (int i = 0; i < 40; ++i) {
    PlanRequest r;
    r.goal = rvec_from_az_el_deg(-20.0 + i, 5.0);
    flood.write(wire::plan_request_msg({{88u, i + 1}, "narx", r, {}, {}}).msg);
  }
  std::set<std::int64_t> answered;
  int refused = 0;
  flood.take_plan_replies(
      88u,
      [&](const wire::PlanReplyMsg& m) {
        answered.insert(m.header.sequence_number);
        if (m.status == eyeplant_interfaces_srv_dds__STATUS_OVER_LIMIT) {
          ++refused;
          EXPECT_NE(wire::read_string(m.message).find("as many requests queued"), std::string::npos);
        }
        return answered.size() == 40;
      },
      std::chrono::seconds(60));
  EXPECT_EQ(answered.size(), 40u);  // every request answered, refused or planned
  EXPECT_GT(refused, 0);
  // the well-behaved client with in-flight beyond the bound still gets everything done (it backs off)
  std::vector<PlanRequest> many(12);
  for (int i = 0; i < 12; ++i) many[i].goal = rvec_from_az_el_deg(2.0 * i - 10.0, 0.0), many[i].durations_ms = {70};
  int ok = 0;
  c.plan_all(many, "linear", 12, [&](const client::RemotePlan& p) { ok += p.saccade.ok(); });
  EXPECT_EQ(ok, 12);
}

// A seeded fuzz of every field of both requests, bounded in time: every request is answered, none succeeds with
// a number that is not finite or a state beyond the range, the server stays flat in memory and answers a good
// plan promptly afterwards.
TEST(Hostile, FuzzedRequestsAreAllAnsweredAndNoneSucceedsWithBadNumbers) {
  const Env env("hostile_fuzz", 145);
  auto srv = env.server("s1");
  client::RemoteClient good(env.remote());
  good.wait_for_servers();
  test::RawParticipant fuzz(env.domain, EYEPLANT_DDS_CONFIG, "s1");
  fuzz.wait_matched();
  const std::uint64_t me = 4242;
  test::RequestFuzzer fuzzer(2020, me);
  const double rss0 = static_cast<double>(rss_kb(srv->pid()));
  std::set<std::int64_t> plans_sent, steps_sent;
  // beyond the wire's bounds a sample cannot even be written
  {
    wire::StepRequestMsg m{};
    std::vector<wire::MotorMsg> u(10001);
    m = step_msg(me, 100000, 0, false, Vec3::Zero(), u);
    EXPECT_THROW(fuzz.write(m), wire::DdsError);
  }
  // in bursts of 100, each read before the next as a client reads its replies: a client that leaves more than the
  // server's bound of replies untaken (outbox_per_client, 256) loses the rest, by design (the Limits test)
  std::set<std::int64_t> answered;
  std::size_t steps_answered = 0;
  for (std::int64_t burst = 0; burst < 6; ++burst) {
    for (std::int64_t seq = burst * 100 + 1; seq <= burst * 100 + 100; ++seq)
      (fuzzer.write_one(fuzz, seq) ? plans_sent : steps_sent).insert(seq);
    if (answered.size() < plans_sent.size())
      fuzz.take_plan_replies(
          me,
          [&](const wire::PlanReplyMsg& m) {
            EXPECT_TRUE(plans_sent.count(m.header.sequence_number)) << m.header.sequence_number;
            EXPECT_TRUE(answered.insert(m.header.sequence_number).second)
                << "answered twice: " << m.header.sequence_number;
            expect_sound(m, "plan " + std::to_string(m.header.sequence_number));
            return answered.size() == plans_sent.size();
          },
          std::chrono::seconds(60));
    ASSERT_EQ(answered.size(), plans_sent.size()) << "burst " << burst;
    // every step request is answered to the participant that wrote it, whatever client id its header forged
    if (steps_answered < steps_sent.size())
      fuzz.take_step_replies(
          [&](const wire::StepAnswer& a) {
            EXPECT_TRUE(steps_sent.count(a.header.sequence_number)) << a.header.sequence_number;
            expect_sound(a, "step " + std::to_string(a.header.sequence_number));
            return ++steps_answered == steps_sent.size();
          },
          std::chrono::seconds(30));
    ASSERT_EQ(steps_answered, steps_sent.size()) << "burst " << burst;
  }
  const double prompt = good_plan_ms(good);
  const double rss1 = static_cast<double>(rss_kb(srv->pid()));
  std::printf("fuzz: %zu plans and %zu steps; server RSS %.0f -> %.0f MB; a good plan afterwards in %.1f ms\n",
              plans_sent.size(), steps_sent.size(), rss0 / 1024, rss1 / 1024, prompt);
  EXPECT_LT(prompt, kHeldBackMs);
  EXPECT_LT(rss1, rss0 + 64 * 1024);  // a bound on what 600 requests may leave behind
  EXPECT_TRUE(srv->running());
}

// Issue 35: nine narx plans, each on another plant, at a server that holds four. A plant evicted while its surrogate
// trained was destroyed on its own training thread, which then joined itself: the server aborted ("Resource deadlock
// avoided") about 17 s later. Every request is answered with a status (planned, or refused with a sentence), the
// server stays up and plans on.
TEST(Hostile, PlantsEvictedWhileTheirSurrogatesTrainLeaveTheServerUpAndEveryRequestAnswered) {
  const Env env("hostile_evicted", 180);
  auto srv = env.server("s1", 2, {"--surrogate-recipe", "quick", "--max-plants", "4"});
  test::RawParticipant raw(env.domain, EYEPLANT_DDS_CONFIG, "s1");
  raw.wait_matched();
  const auto got = nine_plant_plans(raw, 35u);
  EXPECT_EQ(got.size(), 9u) << srv->output();
  for (const auto& [seq, reply] : got) {
    const auto& [status, message] = reply;
    EXPECT_TRUE(status == eyeplant_interfaces_srv_dds__STATUS_OK ||
                status == eyeplant_interfaces_srv_dds__STATUS_OVER_LIMIT)
        << seq << ": " << status << " " << message;
    if (status != eyeplant_interfaces_srv_dds__STATUS_OK) {
      EXPECT_FALSE(message.empty()) << seq;
    }
  }
  ASSERT_TRUE(srv->running()) << srv->output();
  client::RemoteClient good(env.remote());
  good.wait_for_servers();
  good_plan_ms(good);
  EXPECT_EQ(srv->output().find("terminate called"), std::string::npos) << srv->output();
  EXPECT_NE(srv->output().find("dropping plant"), std::string::npos) << srv->output();  // plants were evicted
  EXPECT_TRUE(srv->running());
}

// Issue 35: every new plant started its own training at once (nine plants: 33 threads, RSS 14 -> 280 MB). At most
// --trainings run at once, at most --trainings-waiting plants wait for one, and a request beyond is refused with a
// sentence; requests waiting for a training count against their client's --queued-per-client.
TEST(Hostile, TrainingsAreBoundedAndABusyServerRefusesMoreWithASentence) {
  const Env env("hostile_trainings", 181);
  auto srv = env.server(
      "s1", 2, {"--surrogate-recipe", "quick", "--max-plants", "9", "--trainings", "1", "--trainings-waiting", "1"});
  const std::size_t threads0 = proc_status(srv->pid(), "Threads:");
  const double rss0 = static_cast<double>(rss_kb(srv->pid()));
  std::map<std::int64_t, std::pair<int, std::string>> got;
  std::size_t threads1 = 0;
  {
    ThreadWatch watch(srv->pid());
    test::RawParticipant raw(env.domain, EYEPLANT_DDS_CONFIG, "s1");
    raw.wait_matched();
    got = nine_plant_plans(raw, 36u);
    threads1 = watch.most;
  }
  const double rss1 = static_cast<double>(rss_kb(srv->pid()));
  ASSERT_EQ(got.size(), 9u) << srv->output();
  int ok = 0, refused = 0;
  for (const auto& [seq, reply] : got) {
    const auto& [status, message] = reply;
    if (status == eyeplant_interfaces_srv_dds__STATUS_OK)
      ++ok;
    else {
      ++refused;
      EXPECT_EQ(status, eyeplant_interfaces_srv_dds__STATUS_OVER_LIMIT) << seq << ": " << message;
      EXPECT_NE(message.find("1 plant(s) already wait for a training at this server (1 at a time)"), std::string::npos)
          << message;
    }
  }
  std::printf(
      "nine plants, one training at a time, one waiting: %d planned, %d refused; threads %zu -> at most %zu; RSS %.0f "
      "-> %.0f MB\n",
      ok, refused, threads0, threads1, rss0 / 1024, rss1 / 1024);
  EXPECT_GE(ok, 1);
  EXPECT_GE(refused, 1);
  // the server's own lines: never more than one training running
  const std::string log = srv->output();
  const std::regex running("(\\d+) training\\(s\\) running of at most 1");
  int trainings = 0;
  for (auto it = std::sregex_iterator(log.begin(), log.end(), running); it != std::sregex_iterator(); ++it, ++trainings)
    EXPECT_EQ((*it)[1].str(), "1") << log;
  EXPECT_EQ(trainings, ok) << log;
  // one training's threads (its pool thread exists from the start; data generation and the fit add two each) besides
  // the workers' lending: nine trainings at once held nine threads of their own and more
  EXPECT_LE(threads1, threads0 + 4) << threads0 << " -> " << threads1;

  // a client's requests waiting for a training count against its bound of queued requests (4 here). The default
  // recipe's training takes a minute or more, so no request is planned while they come (with the quick recipe a
  // training could end among them on a quiet machine and let later ones through); SIGTERM then answers those waiting.
  EXPECT_TRUE(srv->running());
  srv.reset();
  auto bounded = env.server("s2", 1, {"--queued-per-client", "4"});
  test::RawParticipant one(env.domain, EYEPLANT_DDS_CONFIG, "s2");
  one.wait_matched();
  for (int i = 1; i <= 10; ++i) {
    PlanRequest r;
    r.goal = rvec_from_az_el_deg(-10.0 + 2.0 * i, 0.0);
    r.durations_ms = {90};
    wire::PlanRequestOut out = wire::plan_request_msg({{37u, i}, "narx", r, {}, {}});
    wire::copy_string(out.msg.plant, "{\"cable_stiffness_N\": 31.5}");  // a tenth plant, trained by no one yet
    one.write(out.msg);
    // spaced, so that the worker sets each aside before the next comes: what counts is what waits aside, not a burst
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  std::map<int, int> statuses;
  std::set<std::int64_t> answered;
  auto take = [&](const wire::PlanReplyMsg& m) {
    if (!answered.insert(m.header.sequence_number).second) return false;
    ++statuses[m.status];
    if (m.status == eyeplant_interfaces_srv_dds__STATUS_OVER_LIMIT) {
      EXPECT_NE(wire::read_string(m.message).find("as many requests queued"), std::string::npos)
          << wire::read_string(m.message);
    }
    return answered.size() == 10;
  };
  one.take_plan_replies(37u, take, std::chrono::seconds(2));  // the refusals, at once
  const int over = statuses[eyeplant_interfaces_srv_dds__STATUS_OVER_LIMIT];
  ASSERT_TRUE(bounded->running()) << bounded->output();
  bounded->signal(SIGTERM);
  one.take_plan_replies(37u, take, std::chrono::seconds(20));
  const int waited = statuses[eyeplant_interfaces_srv_dds__STATUS_SHUTTING_DOWN];
  std::printf("ten requests for an untrained plant, 4 queued per client: %d refused, %d waited\n", over, waited);
  EXPECT_EQ(answered.size(), 10u) << bounded->output();
  EXPECT_EQ(over + waited, 10) << bounded->output();
  // 4 waiting aside, or 4 queued and one on the worker before the first was set aside; before, set-aside requests
  // did not count and 9 or 10 were taken
  EXPECT_LE(waited, 5) << "requests waiting for a training did not count against the client's bound";
  EXPECT_EQ(bounded->wait(std::chrono::seconds(20)), 0) << bounded->output();
}

// Issue 35: SIGTERM during a plant's training exited only when the training ended (79 s). The training gives up at
// once (its cancel flag), the request that waited for it is answered shutting_down, and the server exits promptly.
TEST(Hostile, SigtermDuringATrainingExitsPromptlyAndAnswersTheRequestThatWaited) {
  const Env env("hostile_sigterm", 182);
  auto srv = env.server("s1");  // the default recipe: a training of a minute or more
  test::RawParticipant raw(env.domain, EYEPLANT_DDS_CONFIG, "s1");
  raw.wait_matched();
  PlanRequest r;
  r.goal = rvec_from_az_el_deg(10.0, 0.0);
  wire::PlanRequestOut out = wire::plan_request_msg({{38u, 1}, "narx", r, {}, {}});
  wire::copy_string(out.msg.plant, variant(3));
  raw.write(out.msg);
  ASSERT_TRUE(test::eventually([&] { return srv->output().find("training the default one") != std::string::npos; },
                               std::chrono::seconds(60)))
      << srv->output();
  std::this_thread::sleep_for(std::chrono::seconds(2));  // well into the data generation
  const auto t0 = std::chrono::steady_clock::now();
  srv->signal(SIGTERM);
  int status = -1;
  raw.take_plan_replies(
      38u,
      [&](const wire::PlanReplyMsg& m) {
        status = m.status;
        return true;
      },
      std::chrono::seconds(20));
  const int rc = srv->wait(std::chrono::seconds(20));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("SIGTERM during a training: exited in %.1f s\n", s);
  EXPECT_EQ(rc, 0) << srv->output();
  EXPECT_LT(s, 10.0) << srv->output();
  EXPECT_EQ(status, eyeplant_interfaces_srv_dds__STATUS_SHUTTING_DOWN) << srv->output();
}

// Issue 35: two servers started under one id both answered every request. The second finds the first's status
// live and is refused at its start with a sentence; under another id it starts.
TEST(Hostile, ASecondServerUnderALiveIdIsRefusedAtItsStart) {
  const Env env("hostile_same_id", 183);
  auto first = env.server("s1");
  std::vector<std::string> argv = {EYEPLANT_SERVER_BIN, "--id", "s1", "--surrogate", EYEPLANT_TEST_SURROGATE};
  for (const auto& a : env.dds()) argv.push_back(a);
  const auto [rc, out] = test::run(argv, env.dir + "/second.log", std::chrono::seconds(60));
  EXPECT_EQ(rc, 1) << out;
  EXPECT_NE(out.find("another server with id 's1' is live in domain 183"), std::string::npos) << out;
  EXPECT_TRUE(first->running());
  auto other = env.server("s2");
  EXPECT_TRUE(other->running());
}

// Issue 35: a flood of replies a client never reads wrote one warning per dropped reply. At most one line per
// client per second, with the count.
TEST(Hostile, DroppedRepliesAreWarnedOnceASecondWithACount) {
  const Env env("hostile_dropped", 184);
  auto srv = env.server("s1", 2, {"--replies-per-client", "2"});
  {
    test::RawParticipant readerless(env.domain, EYEPLANT_DDS_CONFIG, "s1", false);
    readerless.wait_matched();
    for (int i = 0; i < 60; ++i) {
      PlanRequest r;
      r.goal = Vec3(0.0, NAN, 0.0);  // refused at once: 60 replies in well under a second
      readerless.write(wire::plan_request_msg({{89u, i + 1}, "linear", r, {}, {}}).msg);
    }
    ASSERT_TRUE(test::eventually([&] { return srv->output().find("does not take its replies") != std::string::npos; },
                                 std::chrono::seconds(20)))
        << srv->output();
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  const std::string log = srv->output();
  std::size_t lines = 0;
  for (std::size_t at = log.find("does not take its replies"); at != std::string::npos;
       at = log.find("does not take its replies", at + 1))
    ++lines;
  EXPECT_GE(lines, 1u) << log;
  EXPECT_LE(lines, 3u) << log;  // 58 dropped replies; one line per second
  EXPECT_NE(log.find("dropped 1 reply since the last warning"), std::string::npos) << log;  // the first, at once
  EXPECT_TRUE(srv->running());
}

// Issue 35: one client's heaviest valid plans (2D goals, 64 candidate durations up to 1000 ms) beside a
// well-behaved client's narx plans, on two workers. The fair queue bounded how many plans waited ahead, not what
// they cost: the good client's plans waited p50 1.9-2.2 s, max 3.0 s behind them. Heavy plans now hold at most one
// of the two workers (plan_cost.hpp), so a light plan waits for light work only.
TEST(Hostile, AHeavyClientsPlansDoNotHoldAnothersPastHalfASecond) {
  const Env env("hostile_heavy", 152);
  auto srv = env.server("s1", 2);
  test::RawParticipant heavy(env.domain, EYEPLANT_DDS_CONFIG, "s1");
  heavy.wait_matched();
  client::RemoteClient good(env.remote());
  good.wait_for_servers();
  const auto good_plan = [&] {
    PlanRequest r;
    r.goal = rvec_from_az_el_deg(12.0, -6.0);
    Saccade got;
    const double t0 = now_ms();
    good.plan_all({r}, "narx", 1, [&](const client::RemotePlan& p) { got = p.saccade; });
    EXPECT_TRUE(got.ok()) << got.message;
    return now_ms() - t0;
  };
  const double alone = good_plan();
  constexpr int kHeavy = 20;
  for (int i = 1; i <= kHeavy; ++i) {
    PlanRequest r;
    r.goal = rvec_from_az_el_deg(-20.0 + 2.0 * i, 10.0);
    r.goal_kind = GoalKind::Gaze;
    for (int d = 0; d < 64; ++d) r.durations_ms.push_back(30 + d * 15);  // 30 .. 975 ms
    heavy.write(wire::plan_request_msg({{88u, i}, "narx", r, {}, {}}).msg);
  }
  std::atomic<int> heavy_answered{0};
  std::thread replies([&] {
    heavy.take_plan_replies(
        88u, [&](const wire::PlanReplyMsg&) { return ++heavy_answered == kHeavy; }, std::chrono::seconds(400));
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // both workers had the chance to take heavy plans
  std::vector<double> waits;
  for (int i = 0; i < 12; ++i) waits.push_back(good_plan());
  const int heavy_done_meanwhile = heavy_answered.load();
  replies.join();
  std::sort(waits.begin(), waits.end());
  std::printf(
      "good narx plan: %.1f ms alone; beside %d heavy plans p50 %.1f ms, max %.1f ms (%d heavy answered "
      "meanwhile); all %d heavy plans answered\n",
      alone, kHeavy, waits[waits.size() / 2], waits.back(), heavy_done_meanwhile, heavy_answered.load());
  EXPECT_LT(waits.back(), 500.0);
  EXPECT_LT(heavy_done_meanwhile, kHeavy) << "the heavy plans were not heavy enough to hold a worker meanwhile";
  EXPECT_EQ(heavy_answered.load(), kHeavy);  // heavy plans are slower, not refused
}

// A plan estimated over the server's budget (--max-plan-ms) is refused at once with the estimate, not queued; a plan
// within it is answered.
TEST(Hostile, APlanOverTheServersBudgetIsRefusedWithItsEstimate) {
  const Env env("hostile_budget", 153);
  auto srv = env.server("s1", 1, {"--max-plan-ms", "100"});
  client::RemoteClient c(env.remote());
  c.wait_for_servers();
  PlanRequest heavy, light;
  heavy.goal = light.goal = rvec_from_az_el_deg(10.0, 5.0);
  heavy.goal_kind = GoalKind::Gaze;
  for (int d = 0; d < 64; ++d) heavy.durations_ms.push_back(30 + d * 15);
  std::vector<Saccade> got(2);
  c.plan_all({heavy, light}, "narx", 2, [&](const client::RemotePlan& p) { got[p.index] = p.saccade; });
  EXPECT_EQ(got[0].status, PlanStatus::InvalidRequest) << got[0].message;
  EXPECT_NE(got[0].message.find("over this server's budget of 100 ms a plan (--max-plan-ms)"), std::string::npos)
      << got[0].message;
  EXPECT_TRUE(got[1].ok()) << got[1].message;
}
