// Every plan is executed on the physics plant, and every figure a plan reports comes from that run.
#pragma once

#include <vector>

#include "eyeplant/sim/simulation.hpp"

namespace eyeplant {

// The eye settles when its orientation moves less than max_drift_deg over the last window_ms of the run.
struct SettleCriterion {
  int window_ms = 50;
  double max_drift_deg = 0.1;
};

struct SaccadeMetrics {
  double final_error_deg = 0.0;           // line of sight at the end against the goal's line of sight
  double final_rotation_error_deg = 0.0;  // full 3D rotation from the end orientation to the goal (includes torsion)
  double peak_velocity_deg_s = 0.0;       // max |omega|
  bool slack = false;                     // a cable went slack in some sample
  int slack_samples = 0;
  double drift_deg = 0.0;  // rotation over the settle window
  bool settles = false;
};

struct Execution {
  Trajectory trajectory;
  SaccadeMetrics metrics;
  // What drove the run, one per sample, where it was not the plan's commands (a robot reports what its motors held).
  std::vector<Vec6> applied;
  bool feedback = false;  // a robot's bridge corrected the commands by the plan's gains (the closed loop)
};

// Angle between the lines of sight (eye x axis) of two orientations, deg.
double gaze_angle_deg(const Vec3& a, const Vec3& b);
// Rotation angle from a to b, deg.
double rotation_between_deg(const Vec3& a, const Vec3& b);

// The metrics of a run toward `goal`, whoever made it (the physics, or a robot's measurements), sampled every dt_ms.
SaccadeMetrics measure_run(const Trajectory& run, const Vec3& goal, double dt_ms, const SettleCriterion& settle = {});

Execution execute(Integrator& integrator, const Vec3& start, const Vec3& goal, const std::vector<Vec6>& commands,
                  const SettleCriterion& settle = {});

}  // namespace eyeplant
