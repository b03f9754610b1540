// Drives the plant with a command sequence, one sample per command (000: 1 ms, held constant),
// and records what the seeds expose: the eye's rotation vector and head-frame angular velocity,
// the cable tensions and whether any cable was slack. A run that leaves the configured range
// (plant/plant_ranges.hpp: beyond the runaway angle, or no longer finite) stops there.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "eyeplant/integrate/integrator.hpp"

namespace eyeplant {

struct Sample {
  double t_ms = 0.0;
  Vec3 r = Vec3::Zero();        // eye in head, half-radians
  Vec3 omega = Vec3::Zero();    // eye relative to head, head frame, rad/s
  Vec6 tension = Vec6::Zero();  // N, at this state under this sample's command
  std::uint8_t slack_mask = 0;  // bit m: cable m slack
  Vec3 head_r = Vec3::Zero();   // head in world, half-radians (zero without the head)
  bool slack() const { return slack_mask != 0; }
};

// Runaway: the state left the range; CommandOutOfRange: a command outside the accepted range (plant_ranges.hpp)
// came before the run ended; Failed: the integrator gave up.
enum class RunStatus { Completed, Runaway, CommandOutOfRange, Failed };

struct Trajectory {
  std::vector<Sample> samples;  // t = 0 .. N for N commands (fewer when the run stopped early)
  PlantState final_state;  // the last state within the range: the end of a completed run (the start, if it was not)
  RunStatus status = RunStatus::Completed;
  std::string message;  // why the run stopped early
  int slack_samples = 0;
  bool ok() const { return status == RunStatus::Completed; }
};

using Progress = std::function<void(std::size_t done, std::size_t total)>;
// The command applied at sample k, from the command given and the state there (a closed loop, e.g.
// linearize/tracking_feedback.hpp's); the run's samples are of the commands applied.
using CommandLaw = std::function<Vec6(std::size_t k, const PlantState& state, const Vec6& u)>;

// tau_head is empty (no head torque) or has one entry per command; `law` empty: each command as given.
Trajectory simulate(Integrator& integrator, const PlantState& start, std::span<const Vec6> u,
                    std::span<const Vec3> tau_head = {}, const Progress& progress = {}, const CommandLaw& law = {});

}  // namespace eyeplant
