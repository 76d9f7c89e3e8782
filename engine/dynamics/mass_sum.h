// What the parts that carry mass add up to: the rigid body's own (<mass>), point masses, fuel.
#pragma once

#include "math/rotation.h"

namespace kestrel {

// Mass, first moment and inertia about the body reference point O, summed over parts (eq. 2.210-2.213).
struct MassSum {
    double mass = 0.0;                        // [kg]
    Vec3 first_moment_bas = Vec3::Zero();     // S = Σ m·r [kg·m]
    Mat3 inertia_o = Mat3::Zero();            // about O, body axes [kg·m²]

    // Adds a point mass (eq. 2.210 with I_0 = 0).
    void add_point(double m, const Vec3& r_bas)
    {
        mass += m;
        first_moment_bas += m * r_bas;
        inertia_o += m * (r_bas.squaredNorm() * Mat3::Identity() - r_bas * r_bas.transpose());
    }
};

} // namespace kestrel
