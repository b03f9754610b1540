// Orientation conventions of 001 section 2.3: Euler-Rodrigues rotation vectors r = tan(rho/2) n
// ("half-radians"), head-fixed frame x forward, y left, z up.
#pragma once

#include "eyeplant/common/types.hpp"

namespace eyeplant {

// Rotation vector of a unit quaternion (the shorter of q and -q is used).
Vec3 rvec_from_quat(const Quat& q);
// Unit quaternion of a rotation vector: q = (1, r) / sqrt(1 + |r|^2).
Quat quat_from_rvec(const Vec3& r);
// Rotation angle of a unit quaternion, in rad, in [0, pi].
double rotation_angle(const Quat& q);
// Angle-axis vector (log map) of a unit quaternion, in rad.
Vec3 log_map(const Quat& q);

// The line of sight of orientation r: R(r) e_x, head frame (001 eq. 6 measures its azimuth and elevation).
Vec3 gaze_line(const Vec3& r);
// d gaze_line / d r (3 x 3, rank 2: a rotation about the line of sight leaves it where it is).
Mat3 gaze_line_jacobian(const Vec3& r);

// The cross-product matrix: skew(a) b = a x b (000 eq. 8).
Mat3 skew(const Vec3& v);

// Rotation-vector product a o b: rotation b first, then a (Hepp 1990).
Vec3 rvec_compose(const Vec3& a, const Vec3& b);
Vec3 rvec_inverse(const Vec3& r);
// 001 eq. 5: q_ROT = r_G o r_on^-1, the rotation that brings the eye from r_on to r_G, so that
// q_ROT o r_on = r_G. The printed denominator 1 - r_on.r_G is a sign slip; it is 1 + r_on.r_G.
Vec3 rvec_rotation_between(const Vec3& r_on, const Vec3& r_goal);

// 001 eq. 3: head-frame angular velocity from the coordinate velocity dr/dt.
Vec3 omega_from_rdot(const Vec3& r, const Vec3& rdot);
// 001 eq. 19: coordinate velocity from the head-frame angular velocity.
Vec3 rdot_from_omega(const Vec3& r, const Vec3& omega);

// 001 eq. 6: azimuth -2 atan(r_z) (rightward positive) and elevation -2 atan(r_y) (upward positive), in deg.
double azimuth_deg(const Vec3& r);
double elevation_deg(const Vec3& r);
// Torsion 2 atan(r_x) in deg (right-handed about the forward axis x).
double torsion_deg(const Vec3& r);
// The zero-torsion rotation vector of a gaze direction given as azimuth and elevation in deg (inverse of eq. 6).
Vec3 rvec_from_az_el_deg(double azimuth, double elevation);

}  // namespace eyeplant
