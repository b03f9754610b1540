#include "eyeplant/plant/plant_params.hpp"

#include <cmath>

#include "eyeplant/plant/cable_path.hpp"

namespace eyeplant {

namespace {
// 002 Table S1 as printed, in mm: Q (eye), P (head), l0. Order IR, MR, SR, LR, IO, SO.
struct PrintedRow {
  double qx, qy, qz, px, py, pz, l0;
};
constexpr std::array<PrintedRow, kCables> kTableS1 = {{
    {-2.0, -1.4, 40.0, -100.1, 40.7, 7.8, 111.5},    // IR
    {7.7, 39.3, 0.0, -100.1, 51.6, -3.5, 108.6},     // MR
    {-2.0, 0.8, -40.0, -100.1, 40.7, -14.9, 108.8},  // SR
    {7.7, -39.3, 0.0, -100.1, 29.6, -3.5, 127.9},    // LR
    {-11.2, -1.4, 38.3, 45.0, 37.5, 62.0, 72.3},     // IO
    {-11.8, -1.2, -38.1, 45.0, 37.5, -62.0, 72.7},   // SO
}};
}  // namespace

PlantParams default_plant_params() {
  PlantParams p;
  for (int m = 0; m < kCables; ++m) {
    const PrintedRow& row = kTableS1[m];
    p.cables[m].eye_insertion = 1e-3 * Vec3(row.qx, row.qy, -row.qz);
    p.cables[m].head_insertion = 1e-3 * Vec3(row.px, row.py, -row.pz);
    p.cables[m].rest_length = 1e-3 * row.l0;
  }
  return p;
}

std::array<Vec3, kRecti> default_pulley_positions(const PlantParams& p) {
  constexpr double kBehind = 0.85, kOutside = 1.1;  // eye radii
  std::array<Vec3, kRecti> out;
  for (int m = 0; m < kRecti; ++m) {
    // on the straight part of the primary-position path (from where it leaves the globe towards the head point), so
    // that at primary position a wrapped cable runs as it would without the pulley: the first point both behind and
    // outside enough (both grow along that part)
    const Vec3 q = p.cables[m].eye_insertion, head = p.cables[m].head_insertion;
    const Vec3 from = cable_path(q, head, true).leaves, along = (head - from).normalized();
    const double span = (head - from).norm();
    auto enough = [&](double s) {
      const Vec3 w = from + s * along;
      return w.x() <= -kBehind * p.eye_radius && w.norm() >= kOutside * p.eye_radius;
    };
    double lo = 0.0, hi = span;
    if (!enough(hi)) {  // the head point itself is not behind and outside enough: the pulley there
      out[m] = head;
      continue;
    }
    for (int k = 0; k < 60; ++k) (enough(0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
    out[m] = from + hi * along;
  }
  return out;
}

}  // namespace eyeplant
