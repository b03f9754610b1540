#include "plant/plant_params.hpp"

namespace eyeplant {

namespace {
// 002 Table S1 as printed, in mm: Q (eye), P (head), l0. Order IR, MR, SR, LR, IO, SO.
struct PrintedRow {
  double qx, qy, qz, px, py, pz, l0;
};
constexpr std::array<PrintedRow, kCables> kTableS1 = {{
    {-2.0, -1.4, 40.0, -100.1, 40.7, 7.8, 111.5},     // IR
    {7.7, 39.3, 0.0, -100.1, 51.6, -3.5, 108.6},      // MR
    {-2.0, 0.8, -40.0, -100.1, 40.7, -14.9, 108.8},   // SR
    {7.7, -39.3, 0.0, -100.1, 29.6, -3.5, 127.9},     // LR
    {-11.2, -1.4, 38.3, 45.0, 37.5, 62.0, 72.3},      // IO
    {-11.8, -1.2, -38.1, 45.0, 37.5, -62.0, 72.7},    // SO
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

}  // namespace eyeplant
