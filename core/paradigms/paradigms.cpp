#include "eyeplant/paradigms/paradigms.hpp"

#include <cstdio>
#include <random>
#include <stdexcept>

namespace eyeplant {

namespace {
std::string saccade_name(int i) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "s%d", i);
  return buf;
}
}  // namespace

const std::vector<std::string>& paradigm_names() {
  static const std::vector<std::string> n = {"targets-24", "zero-initial", "continuous", "horizontal-continuous"};
  return n;
}

Paradigm make_paradigm(const std::string& name, unsigned seed) {
  Paradigm p;
  p.name = name;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> g(-0.3, 0.3);
  auto random_goals = [&](int n) {
    for (int i = 0; i < n; ++i) {
      const double gy = g(rng), gz = g(rng);
      p.goals.push_back({saccade_name(i), Vec3(0.0, gy, gz)});
    }
  };
  if (name == "targets-24") {
    p.goals = targets_24();
  } else if (name == "zero-initial") {
    random_goals(199);
  } else if (name == "continuous") {
    p.continuous = true;
    random_goals(298);
  } else if (name == "horizontal-continuous") {
    p.continuous = true;
    std::uniform_int_distribution<int> step(0, 50);
    for (int i = 0; i < 202; ++i) p.goals.push_back({saccade_name(i), Vec3(0.0, 0.0, -0.3 + 0.012 * step(rng))});
  } else {
    std::string known;
    for (const auto& n : paradigm_names()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown experiment '" + name + "' (known: " + known + ")");
  }
  return p;
}

}  // namespace eyeplant
