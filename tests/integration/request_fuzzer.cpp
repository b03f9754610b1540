#include "request_fuzzer.hpp"

#include <cmath>
#include <iterator>
#include <vector>

namespace eyeplant::test {

double RequestFuzzer::number(double lo, double hi) {
  static const double specials[] = {NAN, INFINITY, -INFINITY, 1e308, -1e308, 4.9e-324, -0.0, 1e9, -7.0, 8.5};
  if (rng_() % 6 == 0) return specials[rng_() % std::size(specials)];
  return std::uniform_real_distribution<double>(lo, hi)(rng_);
}

std::string RequestFuzzer::text(std::size_t max) {
  std::string s;
  const std::size_t n = rng_() % (max + 1);
  for (std::size_t i = 0; i < n; ++i) s += static_cast<char>(1 + rng_() % 255);
  return s;
}

bool RequestFuzzer::write_one(RawParticipant& p, std::int64_t seq) {
  static const std::string planners[] = {"linear", "narx", "", "quantum", "narx\x01", "linearlinearline"};
  if (rng_() % 2 == 0) {
    wire::PlanRequestMsg m{};
    m.header = {client_id_, seq};
    wire::copy_string(m.planner, rng_() % 4 == 0 ? text(40) : planners[rng_() % std::size(planners)]);
    m.start = {number(-0.05, 0.05), number(-0.35, 0.35), number(-0.35, 0.35)};
    m.goal = {number(-0.05, 0.05), number(-0.35, 0.35), number(-0.35, 0.35)};
    std::vector<int32_t> d(rng_() % 4 == 0 ? rng_() % (wire::kMaxDurations + 1) : rng_() % 4);
    for (int32_t& x : d) x = static_cast<int32_t>(rng_() % 8 == 0 ? rng_() : 10 + rng_() % 200);
    m.durations_ms = {static_cast<uint32_t>(d.size()), static_cast<uint32_t>(d.size()), d.empty() ? nullptr : d.data(),
                      false};
    m.hold_ms = static_cast<int32_t>(rng_() % 5 == 0 ? rng_() : 100 + rng_() % 300);
    std::vector<wire::NamedMsg> w(rng_() % (wire::kMaxWeights + 1));
    for (auto& x : w) {
      wire::copy_string(x.name, rng_() % 3 == 0 ? text(30) : std::string(cost_terms()[rng_() % kCostTerms].name));
      x.value = number(0.0, 30.0);
    }
    m.weights = {static_cast<uint32_t>(w.size()), static_cast<uint32_t>(w.size()), w.empty() ? nullptr : w.data(),
                 false};
    m.has_beta = rng_() % 2;
    m.beta = number(0.0, 0.05);
    m.has_window = rng_() % 2;
    m.window = static_cast<int32_t>(rng_() % 120) - 10;
    p.write(m);
    return true;
  }
  std::vector<wire::MotorMsg> u(rng_() % 8 == 0 ? rng_() % 2000 : rng_() % 40);
  for (auto& x : u)
    for (double& v : x.u) v = number(0.0, 4.0);
  wire::StepRequestMsg m{};
  m.header = {rng_() % 5 == 0 ? rng_() : client_id_, seq};  // some forge another client's id
  m.session = rng_() % 3 == 0 ? 0 : rng_() % 5 == 0 ? rng_() : 1 + rng_() % 8;
  m.surrogate = rng_() % 2;
  m.initial_rvec = {number(-0.1, 0.1), number(-0.35, 0.35), number(-0.35, 0.35)};
  m.commands = {static_cast<uint32_t>(u.size()), static_cast<uint32_t>(u.size()), u.empty() ? nullptr : u.data(),
                false};
  p.write(m);
  return false;
}

}  // namespace eyeplant::test
