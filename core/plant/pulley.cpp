#include "eyeplant/plant/pulley.hpp"

namespace eyeplant {

Vec3 pulley_point(const Mat3& r_he, const Vec3& w0, double f) {
  const Eigen::AngleAxisd aa(r_he);
  return Eigen::AngleAxisd(f * aa.angle(), aa.axis()) * w0;
}

}  // namespace eyeplant
