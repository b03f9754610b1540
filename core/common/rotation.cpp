#include "eyeplant/common/rotation.hpp"

#include <cmath>

namespace eyeplant {

Vec3 rvec_from_quat(const Quat& q) {
  const double w = q.w() >= 0.0 ? q.w() : -q.w();
  const Vec3 v = q.w() >= 0.0 ? q.vec() : Vec3(-q.vec());
  return v / w;
}

Quat quat_from_rvec(const Vec3& r) {
  const double s = 1.0 / std::sqrt(1.0 + r.squaredNorm());
  return Quat(s, s * r.x(), s * r.y(), s * r.z());
}

double rotation_angle(const Quat& q) { return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w())); }

Vec3 log_map(const Quat& q) {
  const double sign = q.w() >= 0.0 ? 1.0 : -1.0;
  const Vec3 v = sign * q.vec();
  const double s = v.norm();
  const double w = sign * q.w();
  if (s < 1e-12) return 2.0 * v / w;
  return (2.0 * std::atan2(s, w) / s) * v;
}

// The rotation of r = tan(rho/2) n (001 section 2.3): R = I + 2 / (1 + r.r) (r^ + r^ r^), applied to e_x: a = r x e_x,
// b = r x a.
Vec3 gaze_line(const Vec3& r) {
  const Vec3 a = r.cross(Vec3::UnitX());
  return Vec3::UnitX() + (2.0 / (1.0 + r.squaredNorm())) * (a + r.cross(a));
}

Mat3 gaze_line_jacobian(const Vec3& r) {
  const double s = 1.0 + r.squaredNorm();
  const Vec3 a = r.cross(Vec3::UnitX());
  const Mat3 ex = skew(Vec3::UnitX());
  // da/dr = -e_x^, d(r x a)/dr = -a^ + r^ da/dr, d(2/s)/dr = -4 r' / s^2
  return (2.0 / s) * (-ex - skew(a) - skew(r) * ex) - (4.0 / (s * s)) * (a + r.cross(a)) * r.transpose();
}

Vec3 rvec_compose(const Vec3& a, const Vec3& b) { return (a + b + a.cross(b)) / (1.0 - a.dot(b)); }

Vec3 rvec_inverse(const Vec3& r) { return -r; }

Vec3 rvec_rotation_between(const Vec3& r_on, const Vec3& r_goal) { return rvec_compose(r_goal, rvec_inverse(r_on)); }

Vec3 omega_from_rdot(const Vec3& r, const Vec3& rdot) { return 2.0 * (rdot + r.cross(rdot)) / (1.0 + r.squaredNorm()); }

Vec3 rdot_from_omega(const Vec3& r, const Vec3& omega) { return 0.5 * (omega + omega.cross(r) + omega.dot(r) * r); }

Mat3 skew(const Vec3& v) {
  Mat3 s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

double azimuth_deg(const Vec3& r) { return -2.0 * std::atan(r.z()) * kDegPerRad; }
double elevation_deg(const Vec3& r) { return -2.0 * std::atan(r.y()) * kDegPerRad; }
double torsion_deg(const Vec3& r) { return 2.0 * std::atan(r.x()) * kDegPerRad; }

Vec3 rvec_from_az_el_deg(double azimuth, double elevation) {
  return Vec3(0.0, -std::tan(0.5 * elevation / kDegPerRad), -std::tan(0.5 * azimuth / kDegPerRad));
}

}  // namespace eyeplant
