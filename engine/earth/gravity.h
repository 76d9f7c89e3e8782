// Gravitational acceleration of the planet, in ECEF axes.
#pragma once

#include <Eigen/Core>

#include "earth/planet.h"

namespace kestrel {

// Gravitation only (no centrifugal term: the equations of motion add it when the Earth rotates)
// at ECEF position r_ecef [m], in ECEF components [m/s^2].
//   GravityModel::central: -mu r / |r|^3
//   GravityModel::j2:      gradient of U = mu/r [1 - J2 (a/r)^2 P2(z/r)], P2(s) = (3 s^2 - 1)/2
// Zero vector when mu == 0 or r == 0 (the centre has no defined direction).
Eigen::Vector3d gravitation_ecef(const Planet& planet, const Eigen::Vector3d& r_ecef);

} // namespace kestrel
