// What identification fits the plant to: runs of the commands sent to a robot and the orientations it measured, one
// sample per period. From a recording of `eyeplant bridge --record` (client/bridge: out_u_* is what the bridge sent in
// a period, r_* and w_* what the robot measured at its end) or from a simulation.
#pragma once

#include <string>
#include <vector>

#include "eyeplant/common/types.hpp"

namespace eyeplant {

// One contiguous run. r[i], omega[i]: measured at the end of period i (i = 0..N; i = 0 is the starting state).
// command[i]: the motor angles sent in period i; command[0] is what the motors held before the run. With a latency
// of L periods the motors hold command[max(i - L, 0)] over period i (so a run should start at rest on a hold).
struct IdentificationEpisode {
  std::vector<Vec6> command;
  std::vector<Vec3> r;      // half-radians
  std::vector<Vec3> omega;  // rad/s, head frame
  std::size_t periods() const { return r.empty() ? 0 : r.size() - 1; }
};

struct IdentificationData {
  std::vector<IdentificationEpisode> episodes;
  double sample_time = 1e-3;  // s, one period
  std::size_t periods() const;
};

// The motor range a command saturates at (the bridge's --u-min/--u-max, client/bridge's safety layer).
struct MotorRange {
  double u_min = 0.0, u_max = 8.0;  // rad
};

// The runs of a bridge recording: rows with a state and a command sent, whose robot clock advances by one period;
// shorter runs than min_episode_ms are left out. Throws std::runtime_error with a sentence when the file cannot be read
// or lacks the columns (robot_t_ms, out_u_IR..out_u_SO, r_x..r_z, w_x..w_z).
IdentificationData identification_data_from_recording(const std::string& path, double min_episode_ms = 200.0);

// The runs cut at (1 - held_out) of their periods: `fit` holds their first parts, `check` the rest, each from its
// measured state at the cut (with the motors holding, over the first latency periods, the command sent at the cut:
// exact where the cut falls in a hold). held_out in [0, 0.9]; 0 leaves check empty.
struct HeldOutSplit {
  IdentificationData fit, check;
};
HeldOutSplit split_held_out(const IdentificationData& d, double held_out);

// Why the data cannot identify a plant, or empty: no run, less than min_ms of data in all, a non-finite value, or a
// motor saturated (its command at a bound of `range` in more than 1 % of the periods: the plant then did not get
// what the fit would assume).
std::string identification_data_violation(const IdentificationData& d, const MotorRange& range, double min_ms);

}  // namespace eyeplant
