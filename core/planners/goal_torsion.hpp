// The end torsion of a 2D goal (000 section VIII, 001 section 4): the goal names a line of sight, and the torsion
// about it at which the eye ends is chosen by the costs, with the fixation cost (planners/fixation.hpp) among them.
// Each trial torsion tau fixes the end orientation r_G(tau) = exp(tau g) r_G (g the goal's line of sight) and its
// pretension u*(r_G(tau)) (000 eq. 28), and is planned as the planner plans any goal (the accuracy on the line of
// sight alone); J(tau) is that plan's total cost. The search brackets the torsion between zero and the torsion that
// is cheapest to hold, tau_F (dF/dtau = 0, found with the fixation cost's exact gradient), widens the bracket
// while its best end is an edge, and refines by parabolic steps, as the duration's search does.
#pragma once

#include "eyeplant/planners/planner.hpp"

namespace eyeplant {

// r turned by tau (rad) about its own line of sight.
Vec3 turned_about_gaze(const Vec3& r, double tau);

// tau_F: the torsion about r's line of sight (rad, from r) at which holding the eye costs least, |u*|^2 of eq. 28
// (warm-started from `map` when given); empty when the orientations near r cannot be held.
std::optional<double> fixation_torsion(const PretensionSolver& solver, const EquilibriumMap* map, const Vec3& r);

// The plan of a 2D goal: the least J(tau) over the torsions tried (plan.torsion_sweep), ending at plan.goal.
Plan plan_gaze_goal(const Planner& planner, const PlanRequest& request);

}  // namespace eyeplant
