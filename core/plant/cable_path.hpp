// The path of one cable from its insertion on the globe to its head point (PHYSICS.md). Straight, as in the
// seeds (002 eq. S4: |Q - P|), or wrapped: where the straight segment would enter the globe, the cable runs on
// the great circle through Q and P to the tangent point T, then straight to P. A frictionless wrap passes the
// tension on unchanged, so the cable acts on the eye at T along P - T, and its length is a R + |P - T|.
#pragma once

#include <vector>

#include "eyeplant/common/types.hpp"

namespace eyeplant {

struct CablePath {
  Vec3 leaves = Vec3::Zero();     // where the cable leaves the globe (Q when straight, T when wrapped), head frame
  Vec3 direction = Vec3::Zero();  // unit, from there towards the head point
  double length = 0.0;            // geometric length (without the spindle)
  bool wrapped = false;
};

// q: insertion on the globe (centre at the origin, radius |q|), p: head point (outside the globe).
CablePath cable_path(const Vec3& q, const Vec3& p, bool wrap);

// The cable drawn as a polyline from q to p: straight, or along the wrap's arc (arc_points points from q to the
// tangent point) and then straight (for the 3D view; allocates).
std::vector<Vec3> cable_points(const Vec3& q, const Vec3& p, bool wrap, int arc_points = 8);

}  // namespace eyeplant
