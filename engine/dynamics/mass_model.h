// The generalized 6×6 mass matrix of eq. 2.24 about the body reference point O, inverted once per
// change of mass (not per RK4 stage): eq. 2.25 is then one 6×6 product per stage.
#pragma once

#include "dynamics/mass_sum.h"
#include "dynamics/mass_properties.h"

#include <Eigen/LU>

namespace kestrel {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

// The rigid body's own mass as a sum about O: Steiner's theorem moves its inertia from the centre of mass.
MassSum mass_about_origin(const MassProperties& p);

struct MassModel {
    double mass = 0.0;
    Vec3 first_moment_bas = Vec3::Zero(); // S = m·r_CM (eq. 2.10)
    Vec3 cm_bas = Vec3::Zero();
    Mat3 inertia_o = Mat3::Zero();        // about O, by Steiner's theorem
    Mat6 inverse = Mat6::Zero();          // M⁻¹, by blocks through the inertia about the centre of mass

    explicit MassModel(const MassSum& sum) { set(sum); }
    MassModel() = default;
    // The model of `sum`, written in place (once a step while fuel burns: no 6×6 temporary to copy).
    void set(const MassSum& sum);
};

} // namespace kestrel
