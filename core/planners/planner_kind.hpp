// The planner registry: every planner's traits, declared once and read wherever a planner is named (the CLI, Python,
// the wire, the server, sweeps), so that no layer compares planner names as strings (as MuJoCo MPC's planners all
// read one task). A planner's default weights are the cost table's column of its kind (cost_table.hpp).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace eyeplant {

enum class PlannerKind : int { Linear, Narx, Physics };
inline constexpr int kPlannerKinds = 3;

// The outer loop's candidates (duration_search.hpp): the seeds' sweep 30:20:210 ms, or a bracket of its minimum.
enum class DurationStrategy { Sweep, Bracket };
inline constexpr std::array<std::string_view, 2> kDurationStrategyNames = {"sweep", "bracket"};

// The inner solver of each candidate of a shooting planner: NLopt's L-BFGS or SLSQP on the cost and its adjoint
// gradient (basis_solve.hpp), or Levenberg-Marquardt on the residuals' normal equations (shooting/gauss_newton.hpp).
enum class BasisAlgorithm { Lbfgs, Slsqp, GaussNewton };

struct PlannerTraits {
  PlannerKind kind;
  std::string_view name;     // on the command line, in JSON, on the wire, in Python
  std::string_view summary;  // one line for the help
  bool needs_surrogate;      // plans on the NARX surrogate, which is loaded or trained before the planner can answer
  // Its own duration search: the linear route sweeps (a QP costs 0.1 ms, a whole sweep 2 ms), the nonlinear ones
  // bracket (a candidate costs 0.2-4 ms; docs/model.md "Duration search").
  DurationStrategy duration_strategy;
  // A shooting planner's inner solver (none: not a shooting planner). The physics: Gauss-Newton, 3.7x faster than
  // L-BFGS and nearer the optimum (it has no model error to exploit); narx keeps L-BFGS, the seeds' fmincon's kind,
  // whose plans the validation reports (docs/model.md "Gauss-Newton").
  std::optional<BasisAlgorithm> basis_algorithm;
};

inline constexpr std::array<PlannerTraits, kPlannerKinds> kPlanners = {{
    {PlannerKind::Linear, "linear", "a QP on the plant linearized at the start (000 eq. 23)", false,
     DurationStrategy::Sweep, std::nullopt},
    {PlannerKind::Narx, "narx", "the Gaussian basis on the NARX surrogate (000 Alg. 1-2)", true,
     DurationStrategy::Bracket, BasisAlgorithm::Lbfgs},
    {PlannerKind::Physics, "physics", "the Gaussian basis on the physics itself (RK4 and its sensitivities)", false,
     DurationStrategy::Bracket, BasisAlgorithm::GaussNewton},
}};

// The planner of every command, every Python call and every service request that names none: the seeds' own route.
inline constexpr PlannerKind kDefaultPlanner = PlannerKind::Narx;

constexpr const PlannerTraits& planner_traits(PlannerKind k) { return kPlanners[static_cast<std::size_t>(k)]; }
constexpr std::string_view planner_name(PlannerKind k) { return planner_traits(k).name; }
inline std::string default_planner_name() { return std::string(planner_name(kDefaultPlanner)); }

// The kind of the planner of that name, or empty.
std::optional<PlannerKind> planner_kind(std::string_view name);
// The kind of that name; std::invalid_argument naming the known planners otherwise.
PlannerKind planner_kind_or_throw(std::string_view name);
// "linear, narx, physics"
std::string planner_list();
// "linear (a QP ...), narx (...), physics (...); default narx": for the help of --planner
std::string planner_help();
// Whether the planner of that name plans on the surrogate (false for an unknown name).
bool needs_surrogate(std::string_view planner_name);

}  // namespace eyeplant
