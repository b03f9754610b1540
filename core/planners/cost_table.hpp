// The cost of a saccade as a table of weighted terms (000 eqs. 20-22, 002 eqs. S7-S9, 003 eqs. 5.12-5.13).
// Each term is declared once, in cost_table.cpp: its name (the key on the command line, in JSON and on the
// wire), the papers' symbol for its weight, where it is defined, what it measures, its default weight per
// planner and why, and its residuals (cost_residuals.hpp), from which every planner gets its value and its
// exact derivative. Planners sum the table; validation, the CLI, JSON, the wire and the docs read it.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "eyeplant/common/types.hpp"
#include "eyeplant/planners/planner_kind.hpp"

namespace eyeplant {

enum class CostTerm : int { Duration, Accuracy, Energy, Equilibrium, LastInput, ExpectedAccuracy, Fixation };
inline constexpr int kCostTerms = 7;

// What a goal fixes: the whole orientation (3D, the seeds' goals, zero torsion unless asked), or the line of sight
// alone (2D: the accuracy measures the gaze direction, and the end torsion is whatever the costs choose).
enum class GoalKind : int { Orientation, Gaze };
inline constexpr std::array<std::string_view, 2> kGoalKindNames = {"3d", "2d"};
std::optional<GoalKind> goal_kind_named(std::string_view name);

struct CostSetup;
class ResidualSink;

struct CostTermSpec {
  CostTerm term;
  std::string_view name;      // "accuracy"
  std::string_view symbol;    // "lambda_A"
  std::string_view source;    // "000 eq. 21, 002 eq. S8"
  std::string_view measures;  // what the term is, in which units
  std::array<double, kPlannerKinds> default_weight;
  std::string_view why;  // why those defaults
  void (*residuals)(const CostSetup& setup, ResidualSink& sink);
  bool gaze_goals_only;  // its default weight holds for 2D goals alone (for a 3D goal the term is a constant of the
                         // goal)
};

// Every term, in CostTerm order.
const std::array<CostTermSpec, kCostTerms>& cost_terms();
const CostTermSpec& cost_term(CostTerm t);
// The term of that name, or empty.
std::optional<CostTerm> cost_term_named(std::string_view name);
// "duration, accuracy, energy, equilibrium, last_input"
std::string cost_term_names();

// The options of the terms that are not weights: the hyperbolic discount of the duration (000 eq. 20) and
// the accuracy window W (000 eq. 21), the same for every planner (docs/model.md "Linear planner").
inline constexpr double kDefaultBeta =
    1.0 / 147.0;                          // 1/ms: beta = 1/D puts the largest marginal cost at 147 ms (000 Fig. 7b)
inline constexpr int kDefaultWindow = 5;  // samples of the planner's grid after D
// The physics planner's: narx's 15 ms (5 samples of 3 ms) on its 1 ms grid. With 5 samples (5 ms) the 24 targets end
// within 0.68 deg and one does not settle; with 15, within 0.016 deg and all settle (docs/model.md "Physics planner").
inline constexpr int kPhysicsWindow = 15;
inline constexpr int kMaxWindow = 100;  // the widest window a request may ask for (samples)

// The accepted weights: each term's from 0 to kMaxCostWeight (the defaults reach 25; beyond 1e6 a term only
// drowns the others and its products leave double's range), beta from 0 to kMaxBeta per ms (a discount whose
// largest marginal cost lies at 1 ms or later; the default is 1/147).
inline constexpr double kMaxCostWeight = 1e6;
inline constexpr double kMaxBeta = 1.0;

struct CostWeights {
  std::array<double, kCostTerms> lambda{};
  double beta = kDefaultBeta;  // 1/ms
  int window = kDefaultWindow;
  double operator[](CostTerm t) const { return lambda[static_cast<int>(t)]; }
  double& operator[](CostTerm t) { return lambda[static_cast<int>(t)]; }
};
CostWeights default_weights(PlannerKind planner);
// A planner's defaults on a plant with motor noise: the accuracy's weight moves to the expected accuracy, which
// adds the noise's variance to the accuracy of the mean (the rest stays).
CostWeights default_weights(PlannerKind planner, bool motor_noise);
// ... and for a goal of that kind: the terms of 2D goals (gaze_goals_only) are off for a 3D goal.
CostWeights default_weights(PlannerKind planner, bool motor_noise, GoalKind goal);

// What a request changes of a planner's defaults; the rest stay.
struct CostOverrides {
  std::array<std::optional<double>, kCostTerms> lambda{};
  std::optional<double> beta;
  std::optional<int> window;
  bool empty() const;
  CostWeights applied_to(CostWeights base) const;
  // Sets the weight of the term of that name, or "beta" (1/ms) or "window" (samples, a whole number): the one place a
  // weight given from outside is read (the CLI's --weights, the wire's named weights, Python's dict). Throws
  // std::invalid_argument naming the known names for an unknown one, or with cost_weights_violation's sentence for a
  // value the planners refuse.
  void set(std::string_view name, double value);
};
// "duration=1,accuracy=25,energy=0.05": throws std::invalid_argument naming the known terms for an unknown one.
CostOverrides parse_cost_overrides(std::string_view text);
// Why the weights cannot be used (a weight outside 0..kMaxCostWeight, beta outside 0..kMaxBeta, a window outside
// 1..100), or empty.
std::string cost_weights_violation(const CostWeights& w);

// The value of each term (unweighted) and the weighted sum.
struct Costs {
  std::array<double, kCostTerms> value{};
  double total = 0.0;
  double operator[](CostTerm t) const { return value[static_cast<int>(t)]; }
  double& operator[](CostTerm t) { return value[static_cast<int>(t)]; }
};

}  // namespace eyeplant
