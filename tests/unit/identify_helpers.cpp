#include "identify_helpers.hpp"

#include <cstdio>
#include <fstream>

#include "eyeplant/robot/emulated_robot.hpp"
#include "eyeplant/robot/recording.hpp"

namespace eyeplant {

IdentificationData record(const PlantParams& robot, const Vec6& u0, const std::vector<Vec6>& commands, int latency,
                          double noise_r, double noise_w) {
  const PlantModel model(robot);
  EmulatedRobotOptions o;
  o.latency_periods = latency;
  o.noise_r = noise_r, o.noise_w = noise_w;
  EmulatedRobot eye(model, o, Vec3::Zero(), u0);
  IdentificationData d;
  IdentificationEpisode e;
  e.command.push_back(u0);
  e.r.push_back(Vec3::Zero());
  e.omega.push_back(Vec3::Zero());
  for (const Vec6& c : commands) {
    RobotCommand rc;
    rc.u = c;
    const RobotMeasurement m = eye.step(rc);
    e.command.push_back(c);
    e.r.push_back(m.r);
    e.omega.push_back(m.w);
  }
  d.episodes.push_back(std::move(e));
  return d;
}

IdentificationData excited(const PlantParams& nominal, const PlantParams& robot, const ExcitationDesign& d, int latency,
                           double noise_r, double noise_w) {
  Vec6 u0;
  const std::vector<Vec6> u = identification_excitation(PlantModel(nominal), d, &u0);
  return record(robot, u0, u, latency, noise_r, noise_w);
}

void write_recording(const std::string& path, const IdentificationData& d, std::size_t gap_at) {
  std::ofstream f(path);
  f << kRecordHeader << "\n";
  const IdentificationEpisode& e = d.episodes.at(0);
  for (std::size_t i = 0; i < e.r.size(); ++i) {
    char buf[64];
    f << i << "," << i << ",0," << i;
    for (int m = 0; m < kCables; ++m) std::snprintf(buf, sizeof buf, ",%.10g", e.command[i](m)), f << buf;
    for (int m = 0; m < kCables; ++m) std::snprintf(buf, sizeof buf, ",%.10g", e.command[i](m)), f << buf;
    if (i == gap_at) {
      f << ",,,,,,,,,,,,,,,,,,,,,\n";
      continue;
    }
    f << "," << i << "," << i;
    for (int k = 0; k < 3; ++k) std::snprintf(buf, sizeof buf, ",%.12g", e.r[i](k)), f << buf;
    for (int k = 0; k < 3; ++k) std::snprintf(buf, sizeof buf, ",%.12g", e.omega[i](k)), f << buf;
    for (int m = 0; m < kCables; ++m) f << "," << e.command[i](m);
    for (int m = 0; m < kCables; ++m) f << ",0";
    f << "," << i << "\n";
  }
}

}  // namespace eyeplant
