// The planet: reference ellipsoid (or sphere), rotation rate and gravity model.
// Everything a per-step routine needs (b, e^2, e'^2, ...) is derived once here by make_*(), so the
// geodetic conversion and the gravity model stay cheap; always build a Planet through make_*().
#pragma once

namespace kestrel {

enum class GravityModel { central, j2 };

struct Planet {
    double a = 0.0;       // equatorial radius [m]
    double f = 0.0;       // flattening [-] (0 for a sphere)
    double omega = 0.0;   // rotation rate about ECEF +z [rad/s], may be 0
    double mu = 0.0;      // gravitational parameter [m^3/s^2] (0 allowed: no gravity)
    double j2 = 0.0;      // second zonal harmonic [-], used only with GravityModel::j2
    GravityModel gravity = GravityModel::central;

    // Derived by make_ellipsoid()/make_sphere(); do not set by hand.
    double b = 0.0;              // polar radius a(1 - f) [m]
    double e2 = 0.0;             // first eccentricity squared (a^2 - b^2)/a^2 (eq. 1.5)
    double ep2 = 0.0;            // second eccentricity squared (a^2 - b^2)/b^2 (eq. 1.12)
    double e4 = 0.0;             // e2^2 (eq. 1.15, 1.19)
    double a2 = 0.0;             // a^2
    double b2 = 0.0;             // b^2
    double E2 = 0.0;             // a^2 - b^2 (eq. 1.11)
    double one_minus_e2 = 0.0;   // 1 - e2 = b^2/a^2
    double b2_over_a = 0.0;      // b^2/a (eq. 1.24, 1.25)
    bool sphere = true;          // f == 0: geodetic == geocentric, closed form not needed
};

// Throws std::invalid_argument for a <= 0, f outside [0, 1), mu < 0 or any non-finite value.
Planet make_ellipsoid(double a, double f, double omega, double mu, double j2, GravityModel g);
Planet make_sphere(double radius, double omega, double mu, GravityModel g);

// WGS-84 with the constants of the NASA check cases (TM-2015-218675): a = 6378137 m,
// 1/f = 298.257223563, omega = 7.292115e-5 rad/s, mu = 3.986004418e14 m^3/s^2, J2 = 1.08262982e-3.
Planet wgs84();

} // namespace kestrel
