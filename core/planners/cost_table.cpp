#include "eyeplant/planners/cost_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "eyeplant/planners/cost_residuals.hpp"

namespace eyeplant {

namespace {
// 000 eq. 20 (002 eq. S7): J_D = 1 - 1 / (1 + beta D), D in ms.
void duration_residuals(const CostSetup& s, ResidualSink& sink) {
  sink.constant(1.0 - 1.0 / (1.0 + s.beta * s.duration_ms()));
}

// 000 eq. 21 (002 eq. S8): sum over the W samples after D of |x_G - x_{D+t}|^2; for a 2D goal the orientation's
// part measures the line of sight alone (ResidualSink::gaze).
void window_accuracy(const CostSetup& s, ResidualSink& sink, int t) {
  if (s.gaze)
    sink.gaze(t);
  else
    sink.state(t, s.x_goal);
}

void accuracy_residuals(const CostSetup& s, ResidualSink& sink) {
  for (int t = s.k + 1; t <= s.k + s.window; ++t) window_accuracy(s, sink, t);
}

// 000 eq. 22 (002 eq. S9): sum of |u_t - u_{t-1}|^2 over t = 0..D, from the resting command u_{-1}.
void energy_residuals(const CostSetup& s, ResidualSink& sink) {
  for (int t = 0; t <= s.k; ++t) sink.command_change(t);
}

// 003 eq. 5.12: |x_{D+1} - x_D|^2, the state should not move once the saccade is over.
void equilibrium_residuals(const CostSetup& s, ResidualSink& sink) { sink.state_change(s.k + 1); }

// 003 eq. 5.13: |u_D - u_G|^2, the last command should be the goal's pretension.
void last_input_residuals(const CostSetup& s, ResidualSink& sink) { sink.command(s.k, s.u_goal); }

// 000 section VIII, 001 section 4 (Harris and Wolpert 1998): E|x_G - x_t|^2 under the motor noise over the window:
// the accuracy of the mean, plus the variance the noise adds (planners/noise_sensitivity.hpp): for every state of
// the window, every draw's block of commands and every motor, the residual sigma sum_j S_{t,j}[:, c] (u_j(c) - ref_c)
// (the goal's hold after K a constant offset), and the additive noise's share, a constant.
void expected_accuracy_residuals(const CostSetup& s, ResidualSink& sink) {
  for (int t = s.k + 1; t <= s.k + s.window; ++t) window_accuracy(s, sink, t);
  if (!s.noise) return;
  const NoiseSensitivity& n = *s.noise;
  const double scale = s.state_scale * n.sigma;
  thread_local std::vector<Vec6> m;  // one block's coefficients, sized once per thread
  if (m.size() < static_cast<std::size_t>(n.hold_steps)) m.resize(static_cast<std::size_t>(n.hold_steps));
  double additive = 0.0;
  for (int t = s.k + 1; t <= s.k + s.window; ++t)
    for (int j0 = 0; j0 < t; j0 += n.hold_steps) {
      const int j1 = std::min(j0 + n.hold_steps, t), free_end = std::min(j1, s.k + 1);
      for (int c = 0; c < kCables; ++c) {
        Vec6 offset = Vec6::Zero(), all = Vec6::Zero();
        for (int j = j0; j < j1; ++j) {
          const Vec6 col = n.at(t, j).col(c);
          all += col;
          if (j < free_end)
            m[j - j0] = scale * col;
          else
            offset += scale * col * (s.u_goal(c) - n.reference(c));
        }
        additive += (s.state_scale * n.additive * all).squaredNorm();
        if (free_end > j0)
          sink.channel_commands(c, j0, std::span<const Vec6>(m.data(), static_cast<std::size_t>(free_end - j0)),
                                n.reference(c), offset);
        else
          sink.constant(offset.squaredNorm());
      }
    }
  sink.constant(additive);
}

// 000 section VIII (its ref. 17): the effort of holding the end orientation, |u_G|^2 with u_G = u*(r_G) the pretension
// of 000 eq. 28 there (its own objective's value). Within one plan r_G is fixed and the term is a constant; the
// torsion of a 2D goal's r_G is chosen with it (planners/goal_torsion.hpp), through its exact gradient with respect to
// r_G (planners/fixation.hpp).
void fixation_residuals(const CostSetup& s, ResidualSink& sink) { sink.constant(s.u_goal.squaredNorm()); }

const std::array<CostTermSpec, kCostTerms> kTerms = {{
    {CostTerm::Duration,
     "duration",
     "lambda_D",
     "000 eq. 20, 002 eq. S7",
     "1 - 1/(1 + beta D), D in ms (beta: --beta, 1/ms)",
     {1.0, 1.0, 1.0},
     "000 Table II and 002 for every planner",
     duration_residuals,
     false},
    {CostTerm::Accuracy,
     "accuracy",
     "lambda_A",
     "000 eq. 21, 002 eq. S8",
     "sum of |x_G - x_t|^2 over the W samples after D (--window); "
     "linear: local state in deg and deg/s; narx and physics: rad/2 and rad/s",
     {0.33, 25.0, 25.0},
     "000 Table II (linear) and 002 (narx; physics: narx's, in the same units); the linear route measures in deg "
     "because with rad a missed 6 deg goal cost less "
     "than 40 ms of duration, and small saccades were given up",
     accuracy_residuals,
     false},
    {CostTerm::Energy,
     "energy",
     "lambda_E",
     "000 eq. 22, 002 eq. S9",
     "sum of |u_t - u_{t-1}|^2 over t = 0..D, from the resting command, rad^2",
     {0.67, 0.05, 0.05},
     "000 Table II (linear) and 002 (narx; physics: narx's)",
     energy_residuals,
     false},
    {CostTerm::Equilibrium,
     "equilibrium",
     "lambda_eq",
     "003 eq. 5.12",
     "|x_{D+1} - x_D|^2, in the units of accuracy",
     {0.33, 0.0, 0.0},
     "linear: equal to lambda_A, being an accuracy term on the state's change after D; narx and physics: off, as in "
     "002",
     equilibrium_residuals,
     false},
    {CostTerm::LastInput,
     "last_input",
     "lambda_uacc",
     "003 eq. 5.13",
     "|u_D - u_G|^2, the last command against the goal's pretension, rad^2",
     {1.0, 1.0, 1.0},
     "the least power of ten at which a 22 deg saccade settles (drift <= 0.1 deg over the last 50 ms; 0.1 drifts 0.29 "
     "deg)",
     last_input_residuals,
     false},
    {CostTerm::ExpectedAccuracy,
     "expected_accuracy",
     "lambda_A (noise)",
     "000 section VIII, 001 section 4",
     "accuracy of the mean plus the variance the motor noise adds over the window, in the units of accuracy (the plant "
     "linearized at the goal)",
     {0.0, 0.0, 0.0},
     "off without motor noise; with it, each planner's accuracy weight moves here (the seeds' proposal: the quadratic "
     "control cost emerges "
     "from the expected accuracy)",
     expected_accuracy_residuals,
     false},
    {CostTerm::Fixation,
     "fixation",
     "lambda_F",
     "000 section VIII (ref. 17), 000 eq. 28",
     "|u_G|^2, the least-norm pretension that holds the end orientation (eq. 28's value there), rad^2; d/dr_G by the "
     "envelope theorem",
     {1.0, 1.0, 1.0},
     "2D goals only (a 3D goal fixes it); the weight of last_input, in the same units (rad^2): holding the end costs "
     "as much per rad^2 "
     "as missing its pretension at D",
     fixation_residuals,
     true},
}};
}  // namespace

const std::array<CostTermSpec, kCostTerms>& cost_terms() { return kTerms; }

const CostTermSpec& cost_term(CostTerm t) { return kTerms[static_cast<int>(t)]; }

std::optional<CostTerm> cost_term_named(std::string_view name) {
  for (const CostTermSpec& s : kTerms)
    if (s.name == name) return s.term;
  return std::nullopt;
}

std::string cost_term_names() {
  std::string names;
  for (const CostTermSpec& s : kTerms) names += (names.empty() ? "" : ", ") + std::string(s.name);
  return names;
}

std::optional<GoalKind> goal_kind_named(std::string_view name) {
  for (std::size_t k = 0; k < kGoalKindNames.size(); ++k)
    if (kGoalKindNames[k] == name) return static_cast<GoalKind>(k);
  return std::nullopt;
}

CostWeights default_weights(PlannerKind planner) {
  CostWeights w;
  for (const CostTermSpec& s : kTerms)
    w[s.term] = s.gaze_goals_only ? 0.0 : s.default_weight[static_cast<int>(planner)];
  if (planner == PlannerKind::Physics) w.window = kPhysicsWindow;
  return w;
}

CostWeights default_weights(PlannerKind planner, bool motor_noise, GoalKind goal) {
  CostWeights w = default_weights(planner, motor_noise);
  if (goal == GoalKind::Gaze)
    for (const CostTermSpec& s : kTerms)
      if (s.gaze_goals_only) w[s.term] = s.default_weight[static_cast<int>(planner)];
  return w;
}

CostWeights default_weights(PlannerKind planner, bool motor_noise) {
  CostWeights w = default_weights(planner);
  if (motor_noise) {
    w[CostTerm::ExpectedAccuracy] = w[CostTerm::Accuracy];
    w[CostTerm::Accuracy] = 0.0;
  }
  return w;
}

bool CostOverrides::empty() const {
  for (const auto& l : lambda)
    if (l) return false;
  return !beta && !window;
}

CostWeights CostOverrides::applied_to(CostWeights base) const {
  for (int i = 0; i < kCostTerms; ++i)
    if (lambda[i]) base.lambda[i] = *lambda[i];
  if (beta) base.beta = *beta;
  if (window) base.window = *window;
  return base;
}

void CostOverrides::set(std::string_view name, double value) {
  CostWeights check;  // the value alone, against the rules every plan's weights are held to
  const std::optional<CostTerm> term = cost_term_named(name);
  if (term)
    check[*term] = value;
  else if (name == "beta")
    check.beta = value;
  else if (name == "window") {
    if (!(std::abs(value) <= kMaxWindow && value == std::round(value)))  // NaN too
      throw std::invalid_argument("the accuracy window W must be a whole number of samples, 1 to " +
                                  std::to_string(kMaxWindow));
    check.window = static_cast<int>(value);
  } else {
    throw std::invalid_argument("unknown cost term '" + std::string(name) + "' (the terms are " + cost_term_names() +
                                ", and beta and window)");
  }
  if (const std::string why = cost_weights_violation(check); !why.empty()) throw std::invalid_argument(why);
  if (term)
    lambda[static_cast<int>(*term)] = value;
  else if (name == "beta")
    beta = value;
  else
    window = check.window;
}

CostOverrides parse_cost_overrides(std::string_view text) {
  CostOverrides o;
  std::size_t from = 0;
  while (from <= text.size()) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    const std::string_view item = text.substr(from, comma - from);
    from = comma + 1;
    if (item.empty()) continue;
    const std::size_t eq = item.find('=');
    const std::string_view name = item.substr(0, eq);
    if (!cost_term_named(name))
      throw std::invalid_argument("unknown cost term '" + std::string(name) + "' (the terms are " + cost_term_names() +
                                  ")");
    double v = 0.0;
    const std::string_view number = eq == std::string_view::npos ? std::string_view() : item.substr(eq + 1);
    const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), v);
    if (number.empty() || ec != std::errc() || end != number.data() + number.size() || !std::isfinite(v) || v < 0.0)
      throw std::invalid_argument("the weight of '" + std::string(name) + "' must be a non-negative number (got '" +
                                  std::string(item) + "')");
    o.set(name, v);
  }
  return o;
}

std::string cost_weights_violation(const CostWeights& w) {
  std::ostringstream why;
  for (const CostTermSpec& s : kTerms)
    if (!(w[s.term] >= 0.0 && w[s.term] <= kMaxCostWeight)) {  // NaN fails too
      why << "the weight of '" << s.name << "' is " << w[s.term] << ", outside the accepted 0 .. " << kMaxCostWeight;
      return why.str();
    }
  if (!(w.beta >= 0.0 && w.beta <= kMaxBeta))
    why << "beta is " << w.beta << " per ms, outside the accepted 0 .. " << kMaxBeta;
  else if (w.window < 1 || w.window > kMaxWindow)
    why << "the accuracy window W must be 1 to " << kMaxWindow << " samples (got " << w.window << ")";
  return why.str();
}

}  // namespace eyeplant
