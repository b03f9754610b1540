// The service's pieces without DDS: step sessions belong to the participant that opened them and step as the
// physics and the surrogate do; the job queue hands every job to exactly one worker, clients in turn, each client
// bounded, and drains on close.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <set>
#include <thread>

#include "eyeplant/integrate/rk4.hpp"
#include "eyeplant/surrogate/narx_file.hpp"
#include "job_queue.hpp"
#include "sessions.hpp"
#include "surrogate_helpers.hpp"

using namespace eyeplant;
using eyeplant::server::ClientKey;
using eyeplant::server::FairQueue;
using eyeplant::server::Sessions;
using eyeplant::wire::ReplyStatus;

namespace {
// One planner set for the file: the seeds' plant with the tests' small surrogate.
const std::shared_ptr<PlannerSet>& plant() {
  static const std::shared_ptr<PlannerSet> set = [] {
    const PlantModel model(default_plant_params());
    const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / "eyeplant_sessions_surrogate.json";
    save_narx(path, test::small_surrogate(model));
    return std::make_shared<PlannerSet>(default_plant_params(), path);
  }();
  return set;
}
PlannerSet& planners() { return *plant(); }

ClientKey key(std::uint8_t b) {
  ClientKey k{};
  k.fill(b);
  return k;
}

std::vector<Vec6> commands(int n, double lr) {
  std::vector<Vec6> u(static_cast<std::size_t>(n), Vec6::Constant(2.0));
  for (Vec6& x : u) x(LR) = lr;
  return u;
}
}  // namespace

TEST(Sessions, StepsContinueThePhysicsAsOneRunWould) {
  Sessions sessions(std::chrono::seconds(300));
  const Vec3 start(0.0, 0.02, -0.03);
  const auto a = sessions.step(key(1), 0, false, start, commands(30, 2.6), plant());
  ASSERT_EQ(a.status, ReplyStatus::Ok) << a.message;
  ASSERT_EQ(a.states.size(), 31u);
  const auto b = sessions.step(key(1), a.session, false, Vec3::Zero(), commands(20, 1.6), plant());
  ASSERT_EQ(b.status, ReplyStatus::Ok) << b.message;
  EXPECT_EQ(b.states.front().t_ms, 30.0);
  std::vector<Vec6> all = commands(30, 2.6), tail = commands(20, 1.6);
  all.insert(all.end(), tail.begin(), tail.end());
  Rk4Integrator rk4(planners().model());
  const Trajectory once = simulate(rk4, PlantState::at_rest(start), all);
  EXPECT_EQ(b.states.back().r, once.samples.back().r);
  EXPECT_EQ(b.states.back().t_ms, once.samples.back().t_ms);
}

TEST(Sessions, BelongToTheParticipantThatOpenedThem) {
  Sessions sessions(std::chrono::seconds(300));
  const auto own = sessions.step(key(1), 0, false, Vec3::Zero(), commands(5, 2.5), plant());
  ASSERT_EQ(own.status, ReplyStatus::Ok);
  // another participant with the owner's session id (whatever it writes as its client id) does not reach it
  const auto intruder = sessions.step(key(2), own.session, false, Vec3::Zero(), commands(5, 0.0), plant());
  EXPECT_EQ(intruder.status, ReplyStatus::UnknownSession);
  EXPECT_TRUE(intruder.states.empty());
  const auto next = sessions.step(key(1), own.session, false, Vec3::Zero(), commands(1, 2.5), plant());
  EXPECT_EQ(next.states.front().r, own.states.back().r);  // untouched
  EXPECT_EQ(sessions.size(), 1u);
  sessions.forget(key(1));
  EXPECT_EQ(sessions.size(), 0u);
  EXPECT_EQ(sessions.step(key(1), own.session, false, Vec3::Zero(), commands(1, 2.0), plant()).status,
            ReplyStatus::UnknownSession);
}

TEST(Sessions, SurrogateSessionsFollowTheSurrogateAndKindsDoNotMix) {
  Sessions sessions(std::chrono::seconds(300));
  const std::vector<Vec6> u = commands(8, 2.4);
  const auto s = sessions.step(key(3), 0, true, Vec3::Zero(), u, plant());
  ASSERT_EQ(s.status, ReplyStatus::Ok) << s.message;
  NarxStepper stepper(Vec6::Zero());
  for (const Vec6& c : u) stepper.step(planners().surrogate(), c);
  EXPECT_EQ(s.states.back().r, stepper.state().head<3>());
  EXPECT_EQ(s.states.back().t_ms, 24.0);
  EXPECT_EQ(sessions.step(key(3), s.session, false, Vec3::Zero(), u, plant()).status, ReplyStatus::InvalidRequest);
}

TEST(Sessions, BadInputIsRefusedAndIdleSessionsExpire) {
  Sessions sessions(std::chrono::seconds(0));
  EXPECT_EQ(sessions.step(key(4), 0, false, Vec3::Zero(), {Vec6::Constant(NAN)}, plant()).status,
            ReplyStatus::InvalidRequest);
  const auto far = sessions.step(key(4), 0, false, Vec3(0.0, 0.0, 2.0), commands(1, 2.0), plant());
  EXPECT_EQ(far.status, ReplyStatus::InvalidRequest);
  EXPECT_NE(far.message.find("runaway_angle_deg"), std::string::npos) << far.message;
  EXPECT_EQ(sessions.size(), 0u);
  const auto s = sessions.step(key(4), 0, false, Vec3::Zero(), commands(1, 2.0), plant());
  ASSERT_EQ(s.status, ReplyStatus::Ok);
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  sessions.expire_idle();
  EXPECT_EQ(sessions.size(), 0u);
}

TEST(FairQueue, HandsEachJobToOneWorkerInOrderAndDrainsOnClose) {
  FairQueue<int, int> q(100000, std::chrono::microseconds(0));
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(q.push(1, i));
  EXPECT_EQ(q.size(), 3u);
  EXPECT_EQ(*q.pop(), 0);  // first in, first out within a client
  std::atomic<int> sum{0}, count{0};
  std::vector<std::thread> workers;
  for (int w = 0; w < 3; ++w)
    workers.emplace_back([&] {
      while (std::optional<int> j = q.pop()) {
        sum += *j;
        ++count;
      }
    });
  for (int i = 3; i < 1000; ++i) {
    int job = i;
    ASSERT_TRUE(q.push(i % 7, job));
  }
  q.close();  // what was queued is still handed out, then pop() returns empty
  for (auto& t : workers) t.join();
  EXPECT_EQ(count.load(), 999);
  EXPECT_EQ(sum.load(), 999 * 1000 / 2);
  EXPECT_FALSE(q.pop().has_value());
  int late = 5;
  EXPECT_FALSE(q.push(1, late));  // closed
}

TEST(FairQueue, ClientsTakeTurnsAndEachIsBounded) {
  FairQueue<int, int> q(16, std::chrono::microseconds(0));
  for (int i = 0; i < 16; ++i) ASSERT_TRUE(q.push(1, i));  // a client that queued 16
  int one_more = 16;
  EXPECT_FALSE(q.push(1, one_more));  // its bound
  int other = 100;
  ASSERT_TRUE(q.push(2, other));  // another client's one request
  // the other client's request is among the first two served, not the 17th
  const int first = *q.pop(), second = *q.pop();
  ASSERT_TRUE(first == 100 || second == 100) << first << " " << second;
  EXPECT_EQ(q.drop(1), 15u);  // what the first client still had waiting
  EXPECT_EQ(q.size(), 0u);
}

TEST(FairQueue, PopWaitsForAPush) {
  FairQueue<int, int> q(4);
  std::atomic<bool> got{false};
  std::thread t([&] { got = q.pop().value_or(-1) == 7; });
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_FALSE(got.load());
  int seven = 7;
  q.push(3, seven);
  t.join();
  EXPECT_TRUE(got.load());
}

// Issue 35: heavy jobs hold at most heavy_slots workers; a light job behind them is taken while they run, and a
// heavy job waits until done() frees a slot. A client's own jobs keep their order.
TEST(FairQueue, HeavyJobsHoldAtMostTheirSlotsAndLightOnesPassThem) {
  FairQueue<int, int> q(
      16, std::chrono::microseconds(0), [](int j) { return j >= 100; }, 1);
  int h1 = 100, h2 = 101, light = 1, mine_after_heavy = 2;
  ASSERT_TRUE(q.push(1, h1));
  ASSERT_TRUE(q.push(1, h2));
  ASSERT_TRUE(q.push(2, light));
  ASSERT_TRUE(q.push(3, mine_after_heavy));
  const int first = *q.pop();
  EXPECT_TRUE(first == 100 || first == 1 || first == 2) << first;
  std::vector<int> taken = {first};
  for (int i = 0; i < 2; ++i) taken.push_back(*q.pop());  // the heavy slot is held: light ones only, then none
  std::sort(taken.begin(), taken.end());
  EXPECT_EQ(taken, (std::vector<int>{1, 2, 100}));
  EXPECT_EQ(q.size(), 1u);  // 101 waits for the slot
  std::atomic<int> got{-1};
  std::thread worker([&] { got = q.pop().value_or(-2); });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(got.load(), -1) << "a second heavy job started while the first held the only heavy slot";
  q.done(100);
  worker.join();
  EXPECT_EQ(got.load(), 101);
  q.done(1);  // a light job's done() frees nothing
  int h3 = 102;
  ASSERT_TRUE(q.push(4, h3));
  q.close();
  EXPECT_FALSE(q.size() == 0);
  q.done(101);
  EXPECT_EQ(*q.pop(), 102);
  EXPECT_FALSE(q.pop().has_value());
}

// Issue 35: a job a worker set aside (waiting for its plant's surrogate) still counts against its client's bound,
// until it is queued again (within that bound) or answered.
TEST(FairQueue, ParkedJobsCountAgainstTheirClientsBound) {
  FairQueue<int, int> q(2, std::chrono::microseconds(0));
  int a = 1, b = 2, c = 3, d = 4;
  ASSERT_TRUE(q.push(1, a));
  ASSERT_TRUE(q.push(1, b));
  q.park(1);  // a worker took job 1 and set it aside, and job 2
  q.park(1);
  ASSERT_EQ(*q.pop(), 1);
  ASSERT_EQ(*q.pop(), 2);
  EXPECT_EQ(q.parked(1), 2u);
  EXPECT_FALSE(q.push(1, c));  // two aside: the client is at its bound, its queue empty
  EXPECT_EQ(q.size(), 0u);
  ASSERT_TRUE(q.push(2, d));  // another client is not
  ASSERT_EQ(*q.pop(), 4);
  int back = 1;
  ASSERT_TRUE(q.requeue(1, back));  // one comes back, within the bound it was counted in
  EXPECT_EQ(q.parked(1), 1u);
  EXPECT_FALSE(q.push(1, c));
  q.unpark(1);  // the other was answered where it waited
  EXPECT_EQ(q.parked(1), 0u);
  EXPECT_EQ(*q.pop(), 1);
  EXPECT_TRUE(q.push(1, c));
  q.close();
  int late = 9;
  q.park(1);
  EXPECT_FALSE(q.requeue(1, late));  // closed: stays with the caller, no longer counted
  EXPECT_EQ(q.parked(1), 0u);
}
