#include "dynamics/mass_model.h"

namespace kestrel {

MassSum mass_about_origin(const MassProperties& p)
{
    MassSum sum;
    sum.add_point(p.mass, p.cm_bas);
    sum.inertia_o += p.inertia_cm;
    return sum;
}

void MassModel::set(const MassSum& sum)
{
    mass = sum.mass;
    first_moment_bas = sum.first_moment_bas;
    cm_bas = sum.first_moment_bas / sum.mass;
    inertia_o = sum.inertia_o;
    // Eq. 2.24 is M = [m·1, −S×; S×, I_O]. Its Schur complement about the m·1 block is
    // I_O + S×S×/m, the inertia about the centre of mass (Steiner), so the 6×6 inverse comes from one
    // 3×3 inverse: far cheaper than a general factorisation, and it runs once a step when fuel burns.
    const Mat3 s_cross = skew(first_moment_bas);
    const Mat3 inertia_cm = inertia_o + s_cross * s_cross / mass;
    const Mat3 inertia_cm_inv = inertia_cm.inverse();
    const Mat3 coupling = s_cross * inertia_cm_inv / mass; // S× P⁻¹ / m
    inverse.topLeftCorner<3, 3>() = Mat3::Identity() / mass - coupling * s_cross / mass;
    inverse.topRightCorner<3, 3>() = coupling;
    inverse.bottomLeftCorner<3, 3>() = -inertia_cm_inv * s_cross / mass;
    inverse.bottomRightCorner<3, 3>() = inertia_cm_inv;
}

} // namespace kestrel
