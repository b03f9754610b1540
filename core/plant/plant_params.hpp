// Every constant of the plant, in SI units, with the seeds' values as defaults.
// 002 eqs. S1-S5 and Table S1 for the eye; 003 Table 8.1 for the head on the neck.
#pragma once

#include <array>

#include "eyeplant/common/types.hpp"

namespace eyeplant {

// One cable (002 Table S1): eye insertion Q in the eye frame, head point P in the head frame, rest length l0.
struct CableParams {
  Vec3 eye_insertion;   // m, eye frame (equals the head frame at primary position)
  Vec3 head_insertion;  // m, head frame
  double rest_length;   // m
};

// 003 sections 3.1.2-3.2 and Table 8.1 ("Neck" column). Units as the table's physics implies:
// inertia kg m^2, neck stiffness N m / rad, neck damping N m s. The caption of 003 Fig. 6.4
// (K = 1, D = 35, I = 181/215/142) disagrees with the table; the table is used, and gives an
// underdamped head (damping ratio ~0.17 about x) that settles ~10x slower than the eye, as 003 says.
struct HeadParams {
  bool enabled = false;
  Vec3 inertia{0.181, 0.215, 0.142};
  Vec3 neck_stiffness{60.0, 30.0, 50.0};
  Vec3 neck_damping{1.1, 1.1, 1.1};
};

// The numeric bounds the seeds leave open (PHYSICS.md "Ranges").
struct RangeParams {
  double goal_range = 0.3;          // half-radians: |G_y|, |G_z| a planner accepts (001 section 2.2)
  double runaway_angle_deg = 60.0;  // a simulated eye rotated further than this from primary is a runaway
  double tension_floor = 1.0;       // N: the least tension an equilibrium keeps in every cable (003: > 1 N)
  double motor_min = 0.0;           // rad: the motor range of the pseudo-random commands (002 S11, 000 VI-B)
  double motor_max = 3.0;           // rad
  // rad: a command (to the physics, the surrogate or a robot) may leave [motor_min, motor_max] by this much and
  // no more: [-8, 11] rad. The planners' commands reach 6.8 rad (the pretension alone 5.6 rad at the corners of the
  // goal range), the stimulation experiments' pulse 8 rad on top of a hold of about 2 (10.3 rad).
  double command_margin = 8.0;
};

// Motor noise (001 section 4: u~ = (1 + eps) u, eps Gaussian with SD sigma; Harris and Wolpert 1998: noise whose SD
// grows with the signal). Each motor draws its own eps, held for hold_ms; what eps multiplies is the command's change
// from the resting command the run started from (docs/motor-noise.md says why), or the absolute angle. Off when
// both SDs are zero. It acts on every run (simulate, plans' executions, step sessions, the emulated robot), seeded.
enum class NoiseScales { ChangeFromRest, Absolute };
struct MotorNoiseParams {
  double multiplicative_sd = 0.0;  // sigma
  double additive_sd = 0.0;        // rad, independent of the command
  int hold_ms = 1;                 // each draw held this long (1: the physics' sample; 3: the surrogate's step)
  NoiseScales scales = NoiseScales::ChangeFromRest;
  bool on() const { return multiplicative_sd > 0.0 || additive_sd > 0.0; }
};

// Pulleys of the four recti (plant/pulley.hpp), off by default. Positions at primary position, head frame; when a
// configuration turns them on without positions, default_pulley_positions places them (README "Pulleys").
inline constexpr int kRecti = 4;  // IR MR SR LR: the cables 0..3
struct PulleyParams {
  bool enabled = false;
  double fraction =
      0.5;  // of the eye's rotation each pulley follows: 0 fixed in the head, 0.5 the active-pulley hypothesis
  std::array<Vec3, kRecti> position{};  // m
};

enum class IntegratorKind { Rk4, Cvode };

struct IntegratorParams {
  IntegratorKind kind = IntegratorKind::Rk4;
  double sample_time = 1e-3;  // s: commands are held constant over each sample (000: 1 ms)
  // RK4 steps per sample. One 1 ms step stays within 3e-5 deg of CVODE at rtol 1e-12 over 2 s of
  // pseudo-random commands (README "Integrators"); the stiffest mode, D/I ~ 93/s, is far inside its stability region.
  int rk4_substeps = 1;
  double cvode_rtol = 1e-8;
  double cvode_atol = 1e-10;
};

struct PlantParams {
  std::array<CableParams, kCables> cables;
  Vec3 inertia{4.8e-4, 4.3e-4, 4.8e-4};  // kg m^2, diag(I) of 002 eq. S1 (003 Table 8.1 has I_zz = 3.9e-4)
  Vec3 damping{0.04, 0.04, 0.04};        // N m s, diag(D) of 002 eq. S2
  double cable_stiffness = 20.0;         // N, k of 002 eq. S5 (tension = k / l0 * stretch)
  double eye_radius = 0.040;             // m (002: an 80 mm eye)
  // m, r_sp of 002 eq. S4; not given in the seeds. The choice and its figures: README "Spindle radius".
  double spindle_radius = 0.010;
  // Cables wrap around the globe where a straight one would cut through it (PHYSICS.md); off: straight, as in
  // the seeds and every figure of the README.
  bool cable_wrapping = false;
  PulleyParams pulleys;
  MotorNoiseParams motor_noise;
  HeadParams head;
  RangeParams ranges;
  IntegratorParams integrator;
};

// The seeds' plant: Table S1 converted to the head-fixed frame with z up, i.e. the printed
// (Q_x, Q_y, Q_z) become (Q_x, Q_y, -Q_z), likewise for P (PHYSICS.md: the printed vertical axis points down).
PlantParams default_plant_params();

// Each rectus's pulley on the straight part of its primary-position path (after the wrap where the straight one would
// cut the globe), where that part is first 0.85 eye radii behind the centre and 1.1 radii from it (README "Pulleys").
std::array<Vec3, kRecti> default_pulley_positions(const PlantParams& p);

}  // namespace eyeplant
