#include "earth/gravity.h"

#include <cmath>

namespace kestrel {

Eigen::Vector3d gravitation_ecef(const Planet& planet, const Eigen::Vector3d& r_ecef)
{
    const double r2 = r_ecef.squaredNorm();
    if (planet.mu == 0.0 || r2 == 0.0)
        return Eigen::Vector3d::Zero();

    const double r = std::sqrt(r2);
    const double k = -planet.mu / (r2 * r);   // -mu/r^3
    if (planet.gravity == GravityModel::central || planet.j2 == 0.0)
        return k * r_ecef;

    // g = grad U, U = mu/r - mu J2 a^2 (3 z^2 - r^2)/(2 r^5):
    //   g_x,y = -mu x,y/r^3 [1 - 1.5 J2 (a/r)^2 (5 z^2/r^2 - 1)]
    //   g_z   = -mu z/r^3   [1 - 1.5 J2 (a/r)^2 (5 z^2/r^2 - 3)]
    const double j = 1.5 * planet.j2 * planet.a2 / r2;
    const double s = 5.0 * r_ecef.z() * r_ecef.z() / r2;
    const double kxy = k * (1.0 - j * (s - 1.0));
    return {kxy * r_ecef.x(), kxy * r_ecef.y(), k * (1.0 - j * (s - 3.0)) * r_ecef.z()};
}

} // namespace kestrel
