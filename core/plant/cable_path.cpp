#include "eyeplant/plant/cable_path.hpp"

#include <cmath>

namespace eyeplant {

CablePath cable_path(const Vec3& q, const Vec3& p, bool wrap) {
  CablePath c;
  const Vec3 span = p - q;
  c.leaves = q;
  c.length = span.norm();
  c.direction = span * (1.0 / c.length);
  // the straight segment enters the globe when it starts inward; a head point inside the globe cannot wrap
  if (!wrap || span.dot(q) >= 0.0) return c;
  const double a = q.norm(), pn = p.norm();
  if (pn <= a) return c;
  const Vec3 e1 = q / a;
  Vec3 e2 = p - p.dot(e1) * e1;  // in the plane of the centre, Q and P, towards P
  const double e2n = e2.norm();
  if (e2n < 1e-12) return c;  // P straight behind Q: no plane to wrap in
  e2 /= e2n;
  const double angle_p = std::atan2(p.dot(e2), p.dot(e1));
  const double angle_t = angle_p - std::acos(a / pn);  // the tangent point on Q's side
  if (angle_t <= 0.0) return c;
  c.wrapped = true;
  c.leaves = a * (std::cos(angle_t) * e1 + std::sin(angle_t) * e2);
  const Vec3 rest = p - c.leaves;
  const double straight = rest.norm();
  c.direction = rest / straight;
  c.length = a * angle_t + straight;
  return c;
}

std::vector<Vec3> cable_points(const Vec3& q, const Vec3& p, bool wrap, int arc_points) {
  const CablePath c = cable_path(q, p, wrap);
  std::vector<Vec3> points{q};
  if (c.wrapped) {  // the great circle from q to the tangent point: both lie on the globe
    const Quat from = Quat::Identity(), to = Quat::FromTwoVectors(q, c.leaves);
    for (int i = 1; i <= arc_points; ++i) points.push_back(from.slerp(double(i) / arc_points, to) * q);
  }
  points.push_back(p);
  return points;
}

}  // namespace eyeplant
