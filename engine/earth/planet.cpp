#include "earth/planet.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace kestrel {

namespace {

void require_finite(double value, const char* name)
{
    if (!std::isfinite(value))
        throw std::invalid_argument(std::string("planet: ") + name + " must be finite, got "
                                    + std::to_string(value));
}

} // namespace

Planet make_ellipsoid(double a, double f, double omega, double mu, double j2, GravityModel g)
{
    require_finite(a, "equatorial radius a");
    require_finite(f, "flattening f");
    require_finite(omega, "rotation rate omega");
    require_finite(mu, "gravitational parameter mu");
    require_finite(j2, "J2");
    if (a <= 0.0)
        throw std::invalid_argument("planet: equatorial radius a must be > 0 m, got " + std::to_string(a));
    if (f < 0.0 || f >= 1.0)
        throw std::invalid_argument("planet: flattening f must lie in [0, 1), got " + std::to_string(f));
    if (mu < 0.0)
        throw std::invalid_argument("planet: gravitational parameter mu must be >= 0 m^3/s^2, got "
                                    + std::to_string(mu));

    Planet p;
    p.a = a;
    p.f = f;
    p.omega = omega;
    p.mu = mu;
    p.j2 = j2;
    p.gravity = g;

    p.b = a * (1.0 - f);
    p.a2 = a * a;
    p.b2 = p.b * p.b;
    // e^2 = f(2 - f) avoids the cancellation of (a^2 - b^2)/a^2 (eq. 1.5).
    p.e2 = f * (2.0 - f);
    p.one_minus_e2 = (1.0 - f) * (1.0 - f);
    p.ep2 = p.e2 / p.one_minus_e2;   // (a^2 - b^2)/b^2 (eq. 1.12)
    p.e4 = p.e2 * p.e2;
    p.E2 = p.a2 * p.e2;              // a^2 - b^2 (eq. 1.11)
    p.b2_over_a = p.b2 / a;
    p.sphere = (f == 0.0);
    return p;
}

Planet make_sphere(double radius, double omega, double mu, GravityModel g)
{
    return make_ellipsoid(radius, 0.0, omega, mu, 0.0, g);
}

Planet wgs84()
{
    return make_ellipsoid(6378137.0, 1.0 / 298.257223563, 7.292115e-5, 3.986004418e14, 1.08262982e-3,
                          GravityModel::j2);
}

} // namespace kestrel
