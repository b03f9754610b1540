// Soft-tissue pulleys of the recti (001 section 4: Quaia and Optican 1998; Demer 2006). A pulley is a point
// W(R) = R^f W0 that follows the eye's rotation R by the fraction f about the same axis (f = 0: fixed in the head,
// f = 0.5: the active-pulley hypothesis); the cable runs insertion -> W -> head point and pulls the eye towards W.
// What moves the pulley (the muscle's orbital layer, in the hypothesis) takes the cable's reaction on it, not the
// globe: the torque is minus the gradient of the elastic energy with the pulleys held where they are (README
// "Pulleys").
#pragma once

#include "eyeplant/common/types.hpp"

namespace eyeplant {

// W0: the pulley at primary position (head frame); r_he: the eye's rotation in the head. Returns W, head frame.
Vec3 pulley_point(const Mat3& r_he, const Vec3& w0, double fraction);

}  // namespace eyeplant
