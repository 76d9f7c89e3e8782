#include "earth/geodetic.h"

#include <cmath>

namespace kestrel {

Eigen::Vector3d geodetic_to_ecef(const Planet& planet, const Geodetic& g)
{
    const double sin_lat = std::sin(g.lat);
    const double cos_lat = std::cos(g.lat);
    const double chi = std::sqrt(1.0 - planet.e2 * sin_lat * sin_lat);   // (eq. 1.6)
    const double n = planet.a / chi;                                     // prime vertical radius
    const double rho = (n + g.h) * cos_lat;
    return {rho * std::cos(g.lon),                                       // (eq. 1.7)
            rho * std::sin(g.lon),                                       // (eq. 1.8)
            (n * planet.one_minus_e2 + g.h) * sin_lat};                  // (eq. 1.9)
}

namespace {

// Height of a point (r, z) above the ellipsoid, given its geodetic latitude. Used where the
// closed form is unavailable; it is first-order insensitive to an error in the latitude.
double height_from_latitude(const Planet& planet, double r, double z, double lat)
{
    const double s = std::sin(lat);
    const double c = std::cos(lat);
    return r * c + z * s - planet.a * std::sqrt(1.0 - planet.e2 * s * s);
}

} // namespace

namespace {

// Zhu's closed form (eq. 1.10-1.26) up to the height; the latitude is atan2(lat_y, lat_x), left to
// the caller because the height alone is what every RK4 stage needs.
double solve_geodetic(const Planet& planet, double x, double y, double z, double& lat_y, double& lat_x)
{
    const double r2 = x * x + y * y;
    const double r = std::sqrt(r2);                       // (eq. 1.10)

    if (planet.sphere) {
        lat_y = z;
        lat_x = r;
        return std::hypot(r, z) - planet.a;
    }

    const double z2 = z * z;
    const double e2 = planet.e2;
    const double F = 54.0 * planet.b2 * z2;                                // (eq. 1.13)
    const double G = r2 + planet.one_minus_e2 * z2 - e2 * planet.E2;      // (eq. 1.14)

    // G <= 0 within ~e^2 a of the centre (around the evolute of the ellipse), where the closed
    // form has no real solution. Keep a margin (G <= e^2 E^2, ~60 km for WGS-84) and fall back to a
    // finite approximation there: nothing flies there, but NaN must never escape.
    if (G <= e2 * planet.E2) {
        lat_y = z;
        lat_x = planet.one_minus_e2 * r;
        const double lat = (r > 0.0 || z != 0.0) ? std::atan2(lat_y, lat_x) : 0.0;
        return height_from_latitude(planet, r, z, lat);
    }

    const double G2 = G * G;
    const double C = planet.e4 * F * r2 / (G2 * G);                        // (eq. 1.15)
    const double S = std::cbrt(1.0 + C + std::sqrt(C * C + 2.0 * C));      // (eq. 1.16)
    const double P0 = S + 1.0 / S + 1.0;                                   // (eq. 1.17)
    const double P = F / (3.0 * P0 * P0 * G2);                             // (eq. 1.18)
    const double Q = std::sqrt(1.0 + 2.0 * planet.e4 * P);                 // (eq. 1.19)
    // On the axis the radicand cancels to round-off: clamp at 0 so it can never go NaN.
    const double radicand = 0.5 * planet.a2 * (1.0 + 1.0 / Q)
                          - P * planet.one_minus_e2 * z2 / (Q * (1.0 + Q)) - 0.5 * P * r2;
    const double r0 = -(P * e2 * r) / (1.0 + Q) + std::sqrt(radicand > 0.0 ? radicand : 0.0); // (eq. 1.20)
    const double U0 = r - e2 * r0;                                         // (eq. 1.21)
    const double U0_2 = U0 * U0;
    const double U = std::sqrt(U0_2 + z2);                                 // (eq. 1.22)
    const double V = std::sqrt(U0_2 + planet.one_minus_e2 * z2);           // (eq. 1.23)
    const double Z0 = planet.b2_over_a * z / V;                            // (eq. 1.24)
    lat_y = z + planet.ep2 * Z0;                                           // (eq. 1.26)
    lat_x = r;
    return U * (1.0 - planet.b2_over_a / V);                               // (eq. 1.25)
}

} // namespace

Geodetic ecef_to_geodetic(const Planet& planet, const Eigen::Vector3d& r_ecef)
{
    const double x = r_ecef.x(), y = r_ecef.y(), z = r_ecef.z();
    double lat_y = 0.0, lat_x = 0.0;
    const double h = solve_geodetic(planet, x, y, z, lat_y, lat_x);
    // atan2 keeps r = 0 (the poles) exact: +-90 deg without dividing by zero (eq. 1.26); atan2, not
    // arctan(y/x), for the longitude (errata, eq. 1.27); on the axis the longitude is arbitrary: 0.
    const bool on_axis = x == 0.0 && y == 0.0;
    const double lat = (lat_x != 0.0 || lat_y != 0.0) ? std::atan2(lat_y, lat_x) : 0.0;
    const double lon = on_axis ? 0.0 : std::atan2(y, x);
    return {lat, lon, h};
}

double ecef_to_height(const Planet& planet, const Eigen::Vector3d& r_ecef)
{
    double lat_y = 0.0, lat_x = 0.0;
    return solve_geodetic(planet, r_ecef.x(), r_ecef.y(), r_ecef.z(), lat_y, lat_x);
}

Eigen::Matrix3d ecef2ned(double lat, double lon)
{
    const double sl = std::sin(lat);
    const double cl = std::cos(lat);
    const double so = std::sin(lon);
    const double co = std::cos(lon);
    // Rows are the NED unit vectors (north, east, down) written in ECEF components.
    Eigen::Matrix3d m;
    m << -sl * co, -sl * so,  cl,
             -so,       co, 0.0,
         -cl * co, -cl * so, -sl;
    return m;
}

} // namespace kestrel
