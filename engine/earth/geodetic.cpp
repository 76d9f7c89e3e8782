#include "earth/geodetic.h"

#include "math/rotation.h"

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
// iteration is unavailable; it is first-order insensitive to an error in the latitude.
double height_from_latitude(const Planet& planet, double r, double z, double lat)
{
    const double s = std::sin(lat);
    const double c = std::cos(lat);
    return r * c + z * s - planet.a * std::sqrt(1.0 - planet.e2 * s * s);
}

// Bowring's iteration (1976) up to the height, without trigonometric calls: from the parametric
// latitude β, tan φ = (z + e'²·b·sin³β)/(r − e²·a·cos³β), then tan β = (b/a)·tan φ. It starts from the
// point scaled onto the ellipse, tan β₀ = a·z/(b·r). One pass leaves the latitude within ~1e-9 rad
// at flight heights; the height, stationary in the latitude, is then already exact to round-off
// (~1e-9 m), and a second pass makes the latitude so too. The latitude is atan2(lat_y, lat_x), left to
// the caller because the height alone is what every RK4 stage needs.
template <int passes>
double solve_geodetic(const Planet& planet, double x, double y, double z, double& lat_y, double& lat_x)
{
    const double r2 = x * x + y * y;
    const double r = std::sqrt(r2);                       // (eq. 1.10)

    if (planet.sphere) {
        lat_y = z;
        lat_x = r;
        return std::hypot(r, z) - planet.a;
    }

    // Within ~e^2 a of the centre (around the evolute of the ellipse) the iteration has no good start;
    // with a margin (~60 km for WGS-84, where G of eq. 1.14 falls below e^2 E^2) fall back to a finite
    // approximation: nothing flies there, but NaN must never escape.
    const double e2 = planet.e2;
    if (r2 + planet.one_minus_e2 * z * z - e2 * planet.E2 <= e2 * planet.E2) {
        lat_y = z;
        lat_x = planet.one_minus_e2 * r;
        const double lat = (r > 0.0 || z != 0.0) ? std::atan2(lat_y, lat_x) : 0.0;
        return height_from_latitude(planet, r, z, lat);
    }

    double cos_b = planet.b * r, sin_b = planet.a * z; // unnormalised
    for (int i = 0; i < passes; ++i) {
        const double k = 1.0 / std::sqrt(cos_b * cos_b + sin_b * sin_b);
        const double c = cos_b * k, s = sin_b * k;
        lat_y = z + planet.ep2 * planet.b * s * s * s;
        lat_x = r - e2 * planet.a * c * c * c;
        cos_b = planet.a * lat_x;
        sin_b = planet.b * lat_y;
    }
    const double k = 1.0 / std::sqrt(lat_x * lat_x + lat_y * lat_y);
    const double sin_lat = lat_y * k, cos_lat = lat_x * k;
    const double n = planet.a / std::sqrt(1.0 - e2 * sin_lat * sin_lat); // prime vertical radius (eq. 1.6)
    // The distance along the normal from the foot point (N cos φ, N(1 − e²) sin φ) (eq. 1.7-1.9 at h = 0).
    return (r - n * cos_lat) * cos_lat + (z - n * planet.one_minus_e2 * sin_lat) * sin_lat;
}

// Rows are the NED unit vectors (north, east, down) written in ECEF components.
Eigen::Matrix3d ned_axes(double sl, double cl, double so, double co)
{
    Eigen::Matrix3d m;
    m << -sl * co, -sl * so,  cl,
             -so,       co, 0.0,
         -cl * co, -cl * so, -sl;
    return m;
}

} // namespace

Geodetic ecef_to_geodetic(const Planet& planet, const Eigen::Vector3d& r_ecef)
{
    const double x = r_ecef.x(), y = r_ecef.y(), z = r_ecef.z();
    double lat_y = 0.0, lat_x = 0.0;
    const double h = solve_geodetic<2>(planet, x, y, z, lat_y, lat_x);
    // atan2 keeps r = 0 (the poles) exact: +-90 deg without dividing by zero; atan2, not arctan(y/x),
    // for the longitude (errata, eq. 1.27); on the axis the longitude is arbitrary: 0.
    const bool on_axis = x == 0.0 && y == 0.0;
    const double lat = (lat_x != 0.0 || lat_y != 0.0) ? fast_atan2(lat_y, lat_x) : 0.0;
    const double lon = on_axis ? 0.0 : fast_atan2(y, x);
    return {lat, lon, h};
}

void geodetic_frame(const Planet& planet, const Eigen::Vector3d& r_ecef, bool angles, GeodeticFrame& f)
{
    const double x = r_ecef.x(), y = r_ecef.y(), z = r_ecef.z();
    double lat_y = 0.0, lat_x = 0.0;
    f.geo.h = solve_geodetic<2>(planet, x, y, z, lat_y, lat_x);
    // The same conventions as ecef_to_geodetic: latitude 0 at the centre, longitude 0 on the axis.
    const double lat_norm = std::sqrt(lat_x * lat_x + lat_y * lat_y);
    f.sin_lat = lat_norm > 0.0 ? lat_y / lat_norm : 0.0;
    f.cos_lat = lat_norm > 0.0 ? lat_x / lat_norm : 1.0;
    const double r = std::sqrt(x * x + y * y);
    f.sin_lon = r > 0.0 ? y / r : 0.0;
    f.cos_lon = r > 0.0 ? x / r : 1.0;
    f.geo.lat = angles && (lat_x != 0.0 || lat_y != 0.0) ? fast_atan2(lat_y, lat_x) : 0.0;
    f.geo.lon = angles && (x != 0.0 || y != 0.0) ? fast_atan2(y, x) : 0.0;
    f.ecef2ned = ned_axes(f.sin_lat, f.cos_lat, f.sin_lon, f.cos_lon);
}

double ecef_to_height(const Planet& planet, const Eigen::Vector3d& r_ecef)
{
    double lat_y = 0.0, lat_x = 0.0;
    return solve_geodetic<1>(planet, r_ecef.x(), r_ecef.y(), r_ecef.z(), lat_y, lat_x);
}

Eigen::Matrix3d ecef2ned(double lat, double lon)
{
    return ned_axes(std::sin(lat), std::cos(lat), std::sin(lon), std::cos(lon));
}

} // namespace kestrel
