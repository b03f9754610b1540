// Randomized plan and step requests of every field (seeded): numbers in range and out (NaN, infinities, 1e308,
// denormals, -0), garbage and over-long strings, sequences of every length within the wire's bounds, unknown cost
// terms, sessions that exist and that do not, headers that forge other client ids. The hostile tests and the soak
// benchmark write them through a RawParticipant.
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include "raw_participant.hpp"

namespace eyeplant::test {

class RequestFuzzer {
 public:
  RequestFuzzer(std::uint64_t seed, std::uint64_t client_id) : rng_(seed), client_id_(client_id) {}
  // Writes one request with this sequence number; true for a plan, false for a step.
  bool write_one(RawParticipant& p, std::int64_t sequence);

 private:
  double number(double lo, double hi);
  std::string text(std::size_t max);
  std::mt19937_64 rng_;
  std::uint64_t client_id_;
};

}  // namespace eyeplant::test
