// The cost table: each term declared once, named and defaulted for every planner; its residuals give the value
// and an exact gradient (against central differences); overrides parse by name and refuse unknown terms.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "eyeplant/planners/cost_evaluation.hpp"

using namespace eyeplant;

namespace {
struct Trajectory6 {
  CostSetup setup;
  std::vector<Vec6> x, u;
};

Trajectory6 random_trajectory(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> v(-1.0, 1.0);
  Trajectory6 t;
  t.setup.k = 12;
  t.setup.window = 4;
  t.setup.step_ms = 3.0;
  t.setup.beta = 0.01;
  t.setup.state_scale = 2.5;
  for (int i = 0; i < 6; ++i)
    t.setup.x_goal(i) = v(rng), t.setup.u_start(i) = 2.0 + v(rng), t.setup.u_goal(i) = 2.0 + v(rng);
  t.x.resize(t.setup.k + t.setup.window + 1);
  t.u.resize(t.setup.k + 1);
  for (Vec6& x : t.x)
    for (int i = 0; i < 6; ++i) x(i) = v(rng);
  for (Vec6& u : t.u)
    for (int i = 0; i < 6; ++i) u(i) = 2.0 + v(rng);
  return t;
}
}  // namespace

TEST(CostTable, EveryTermIsDeclaredOnceWithItsDefaults) {
  std::set<std::string_view> names;
  for (int i = 0; i < kCostTerms; ++i) {
    const CostTermSpec& t = cost_terms()[i];
    EXPECT_EQ(static_cast<int>(t.term), i);
    EXPECT_TRUE(names.insert(t.name).second) << t.name;
    EXPECT_FALSE(t.symbol.empty());
    EXPECT_FALSE(t.source.empty());
    EXPECT_FALSE(t.measures.empty());
    EXPECT_FALSE(t.why.empty());
    EXPECT_NE(t.residuals, nullptr);
    EXPECT_EQ(cost_term_named(t.name), t.term);
    for (double w : t.default_weight) EXPECT_GE(w, 0.0);
  }
  EXPECT_FALSE(cost_term_named("jerk").has_value());
  // the seeds' weights (000 Table II linear; 002 nonlinear)
  EXPECT_EQ(default_weights(PlannerKind::Linear)[CostTerm::Accuracy], 0.33);
  EXPECT_EQ(default_weights(PlannerKind::Narx)[CostTerm::Accuracy], 25.0);
  EXPECT_EQ(default_weights(PlannerKind::Narx)[CostTerm::Energy], 0.05);
}

TEST(CostTable, GradientOfEveryTermMatchesCentralDifferences) {
  const Trajectory6 t = random_trajectory(3);
  for (const CostTermSpec& term : cost_terms()) {
    CostWeights w;
    w[term.term] = 1.7;  // this term alone
    std::vector<Vec6> dx(t.x.size(), Vec6::Zero()), du(t.u.size(), Vec6::Zero());
    CostGradient g{dx, du};
    const Costs c = evaluate_costs(w, t.setup, t.x, t.u, &g);
    EXPECT_DOUBLE_EQ(c.total, 1.7 * c[term.term]) << term.name;
    auto total = [&](std::vector<Vec6> x, std::vector<Vec6> u) { return evaluate_costs(w, t.setup, x, u).total; };
    const double h = 1e-6;
    for (std::size_t k = 0; k < t.x.size(); ++k)
      for (int i = 0; i < 6; ++i) {
        auto a = t.x, b = t.x;
        a[k](i) += h;
        b[k](i) -= h;
        EXPECT_NEAR(dx[k](i), (total(a, t.u) - total(b, t.u)) / (2 * h), 1e-6) << term.name << " x_" << k;
      }
    for (std::size_t k = 0; k < t.u.size(); ++k)
      for (int i = 0; i < 6; ++i) {
        auto a = t.u, b = t.u;
        a[k](i) += h;
        b[k](i) -= h;
        EXPECT_NEAR(du[k](i), (total(t.x, a) - total(t.x, b)) / (2 * h), 1e-6) << term.name << " u_" << k;
      }
  }
}

TEST(CostTable, TermsMeasureWhatTheSeedsDefine) {
  Trajectory6 t = random_trajectory(5);
  CostWeights w;
  const Costs c = evaluate_costs(w, t.setup, t.x, t.u);
  const CostSetup& s = t.setup;
  EXPECT_DOUBLE_EQ(c[CostTerm::Duration], 1.0 - 1.0 / (1.0 + s.beta * s.k * s.step_ms));  // 000 eq. 20
  double acc = 0.0, energy = 0.0;
  for (int k = s.k + 1; k <= s.k + s.window; ++k) acc += (s.state_scale * (t.x[k] - s.x_goal)).squaredNorm();
  for (int k = 0; k <= s.k; ++k) energy += (t.u[k] - (k == 0 ? s.u_start : t.u[k - 1])).squaredNorm();
  EXPECT_NEAR(c[CostTerm::Accuracy], acc, 1e-12);
  EXPECT_NEAR(c[CostTerm::Energy], energy, 1e-12);
  EXPECT_NEAR(c[CostTerm::Equilibrium], (s.state_scale * (t.x[s.k + 1] - t.x[s.k])).squaredNorm(), 1e-12);
  EXPECT_NEAR(c[CostTerm::LastInput], (t.u[s.k] - s.u_goal).squaredNorm(), 1e-12);
  EXPECT_EQ(c.total, 0.0);  // every weight zero
}

TEST(CostTable, OverridesParseByNameAndRefuseUnknownTerms) {
  const CostOverrides o = parse_cost_overrides("duration=1,accuracy=25,energy=0");
  EXPECT_EQ(o.lambda[static_cast<int>(CostTerm::Accuracy)], 25.0);
  EXPECT_EQ(o.lambda[static_cast<int>(CostTerm::Energy)], 0.0);
  EXPECT_FALSE(o.lambda[static_cast<int>(CostTerm::LastInput)].has_value());
  const CostWeights w = o.applied_to(default_weights(PlannerKind::Linear));
  EXPECT_EQ(w[CostTerm::Accuracy], 25.0);
  EXPECT_EQ(w[CostTerm::LastInput], 1.0);  // the planner's default stays
  try {
    parse_cost_overrides("accuracy=1,jerk=2");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown cost term 'jerk' (the terms are " + cost_term_names() + ")"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(parse_cost_overrides("energy=-1"), std::invalid_argument);
  EXPECT_THROW(parse_cost_overrides("energy=abc"), std::invalid_argument);
  EXPECT_THROW(parse_cost_overrides("energy"), std::invalid_argument);
  EXPECT_THROW(parse_cost_overrides("energy=nan"), std::invalid_argument);
  EXPECT_TRUE(parse_cost_overrides("").empty());
  CostWeights bad;
  bad.window = 0;
  EXPECT_NE(cost_weights_violation(bad).find("window"), std::string::npos);
}

// One setter for every weight given from outside: the validation's own sentence for a refused value, nothing set.
TEST(CostTable, OverridesSetByNameWithTheValidationsRules) {
  CostOverrides o;
  o.set("energy", 0.5);
  o.set("beta", 0.01);
  o.set("window", 7);
  EXPECT_EQ(o.lambda[static_cast<int>(CostTerm::Energy)], 0.5);
  EXPECT_EQ(o.beta, 0.01);
  EXPECT_EQ(o.window, 7);
  CostWeights bad;
  bad[CostTerm::Energy] = -1.0;
  try {
    o.set("energy", -1.0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), cost_weights_violation(bad));
  }
  EXPECT_EQ(o.lambda[static_cast<int>(CostTerm::Energy)], 0.5);  // kept
  EXPECT_THROW(o.set("beta", -0.1), std::invalid_argument);
  EXPECT_THROW(o.set("beta", std::nan("")), std::invalid_argument);
  EXPECT_THROW(o.set("window", 2.5), std::invalid_argument);
  EXPECT_THROW(o.set("window", 0), std::invalid_argument);
  EXPECT_THROW(o.set("window", kMaxWindow + 1), std::invalid_argument);
  EXPECT_THROW(o.set("window", std::nan("")), std::invalid_argument);
  EXPECT_THROW(o.set("jerk", 1.0), std::invalid_argument);
  EXPECT_EQ(o.window, 7);
}

// Issue 35: a weight of 1e308 passed; every weight lies within 0 .. kMaxCostWeight, beta within 0 .. kMaxBeta.
TEST(CostTable, WeightsBeyondTheirFiniteRangeAreRefusedNamingTheRange) {
  CostWeights w = default_weights(PlannerKind::Narx);
  EXPECT_EQ(cost_weights_violation(w), "");
  w[CostTerm::Energy] = kMaxCostWeight;
  EXPECT_EQ(cost_weights_violation(w), "");
  w[CostTerm::Energy] = 1e308;
  EXPECT_EQ(cost_weights_violation(w), "the weight of 'energy' is 1e+308, outside the accepted 0 .. 1e+06");
  w[CostTerm::Energy] = std::nan("");
  EXPECT_NE(cost_weights_violation(w).find("'energy' is nan"), std::string::npos) << cost_weights_violation(w);
  w = default_weights(PlannerKind::Linear);
  w.beta = 1e300;
  EXPECT_EQ(cost_weights_violation(w), "beta is 1e+300 per ms, outside the accepted 0 .. 1");
  // a request's override is held to the same check where it is read (CostOverrides::set)
  try {
    parse_cost_overrides("accuracy=1e308");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'accuracy' is 1e+308"), std::string::npos) << e.what();
  }
}
