// The emulated robot eye: the physics plant advanced one period per command, standing in for the
// six-motor prototype. Commands reach the motors after a set latency (whole periods), the motors follow
// them exactly but for the plant's motor noise (motor angles are the plant's absolute cable winding angles), and the
// measured orientation, angular velocity and motor angles carry Gaussian sensor noise of set SDs. Tensions are reported
// as the plant computes them (the prototype has no tension sensors; an emulated one may as well say them).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>

#include "eyeplant/integrate/integrator.hpp"
#include "eyeplant/plant/plant_perturbation.hpp"
#include "eyeplant/sim/motor_noise.hpp"

namespace eyeplant {

struct EmulatedRobotOptions {
  int latency_periods = 0;   // 0..kMaxLatency
  double noise_r = 0.0;      // SD of each measured rotation-vector component, half-radians
  double noise_w = 0.0;      // rad/s
  double noise_motor = 0.0;  // rad
  unsigned seed = 1;
  // The robot's plant drawn about the model's from a seed (plant_perturbation.hpp): a robot that differs from the
  // model its plans were made on. None: the model's own plant.
  std::optional<PlantPerturbation> plant;
  static constexpr int kMaxLatency = 63;
};

// A command as it travels to the motors: the angles and the stream's sequence number and stamp.
struct RobotCommand {
  Vec6 u = Vec6::Zero();
  std::uint64_t sequence = 0;
  std::int64_t stamp_ns = 0;
};

struct RobotMeasurement {
  double t_ms = 0.0;  // robot time: periods since start x period
  Vec3 r = Vec3::Zero(), w = Vec3::Zero();
  Vec6 motor = Vec6::Zero(), tension = Vec6::Zero();
  bool has_tension = true;
  std::uint64_t command_sequence = 0;  // of the command the motors held over the period just ended
  std::int64_t command_stamp_ns = 0;
};

class EmulatedRobot {
 public:
  // At rest at `start` with the motors at `u_start` (its pretension, for a robot that is to stay put). Throws
  // std::invalid_argument with a sentence for bad options.
  EmulatedRobot(const PlantModel& model, const EmulatedRobotOptions& options, const Vec3& start, const Vec6& u_start);

  // One period: `c` enters the latency line, the motors take the command that leaves it and the plant advances
  // one sample under it; returns the measurement at the period's end. Throws std::runtime_error on a runaway.
  RobotMeasurement step(const RobotCommand& c);

  const PlantState& state() const { return state_; }
  const RobotCommand& applied() const { return applied_; }  // what the motors held over the last period
  const PlantModel& model() const { return integrator_->model(); }

 private:
  EmulatedRobotOptions opt_;
  std::unique_ptr<PlantModel> perturbed_;  // the robot's own plant when options.plant is set
  std::unique_ptr<Integrator> integrator_;
  PlantState state_;
  PlantData data_;
  std::array<RobotCommand, EmulatedRobotOptions::kMaxLatency + 1> line_{};
  std::size_t head_ = 0;
  RobotCommand applied_;
  std::uint64_t periods_ = 0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  MotorNoise motor_noise_;  // the plant's, around the starting command (seeded by options.seed)
};

}  // namespace eyeplant
