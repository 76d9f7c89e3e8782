// Closed-form inertia of homogeneous simple shapes about their own centre, in axes along their edges or
// their axis of symmetry, and Steiner's theorem that moves an inertia to the body reference point
// (eq. 2.210). The structure groups of section 2.7 are built from these.
#pragma once

#include "math/rotation.h"

namespace kestrel {

// A solid box with edge lengths a, b, c along x, y, z: I = m/12·diag(b²+c², a²+c², a²+b²).
Mat3 box_inertia(double m, double a, double b, double c);

// A cylinder of outer radius r_out, inner radius r_in (0: solid) and length l, its axis along body
// axis `axis` (0 x, 1 y, 2 z): I_axis = m(r_out²+r_in²)/2, I_across = m(3(r_out²+r_in²) + l²)/12.
Mat3 cylinder_inertia(double m, double r_out, double r_in, double l, int axis);

// A sphere of outer radius r_out with a concentric hole of radius r_in (0: solid):
// I = 2/5·m·(r_out⁵ − r_in⁵)/(r_out³ − r_in³) about every axis.
Mat3 sphere_inertia(double m, double r_out, double r_in);

// Eq. 2.210: the inertia i_cm of mass m about its own centre, at r_bas from O, taken about O.
Mat3 steiner(const Mat3& i_cm, double m, const Vec3& r_bas);

} // namespace kestrel
