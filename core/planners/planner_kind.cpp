#include "eyeplant/planners/planner_kind.hpp"

#include <stdexcept>

namespace eyeplant {

std::optional<PlannerKind> planner_kind(std::string_view name) {
  for (const PlannerTraits& p : kPlanners)
    if (p.name == name) return p.kind;
  return std::nullopt;
}

PlannerKind planner_kind_or_throw(std::string_view name) {
  if (const std::optional<PlannerKind> k = planner_kind(name)) return *k;
  throw std::invalid_argument("unknown planner '" + std::string(name) + "' (known: " + planner_list() + ")");
}

std::string planner_list() {
  std::string s;
  for (const PlannerTraits& p : kPlanners) s += (s.empty() ? "" : ", ") + std::string(p.name);
  return s;
}

std::string planner_help() {
  std::string s;
  for (const PlannerTraits& p : kPlanners)
    s += (s.empty() ? "" : ", ") + std::string(p.name) + " (" + std::string(p.summary) + ")";
  return s + "; default " + default_planner_name();
}

bool needs_surrogate(std::string_view planner_name) {
  const std::optional<PlannerKind> k = planner_kind(planner_name);
  return k && planner_traits(*k).needs_surrogate;
}

}  // namespace eyeplant
