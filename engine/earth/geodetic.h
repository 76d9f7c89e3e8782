// Geodetic <-> ECEF position conversion and the local NED frame (section 1.4.2).
#pragma once

#include <Eigen/Core>

#include "earth/planet.h"

namespace kestrel {

struct Geodetic {
    double lat;   // geodetic latitude [rad], positive north
    double lon;   // longitude [rad], positive east, in (-pi, pi]
    double h;     // height above the ellipsoid along its normal [m]
};

// The heights a file may give (a start, a trim, the ground's elevation): the range in which the round
// trip below is exact and the atmosphere means something. Outside it a value is a mistake.
inline constexpr double min_file_height = -10e3;  // [m]
inline constexpr double max_file_height = 1000e3; // [m]

// Geodetic position -> ECEF position [m] (eq. 1.5-1.9). Works for a sphere (f = 0) too.
Eigen::Vector3d geodetic_to_ecef(const Planet& planet, const Geodetic& g);

// ECEF position [m] -> geodetic position by two passes of Bowring's iteration, which reach what
// Zhu's closed form (eq. 1.10-1.26) gives to round-off for a third of the work; longitude by
// atan2(y, x) (errata, eq. 1.27: the printed arctan(y/x) loses the quadrant).
// - Sphere (f = 0): direct spherical formula.
// - On the polar axis (r = 0): latitude is exactly +-90 deg, longitude 0.
// - Deep inside the planet (within about e^2 a = 43 km of the centre for WGS-84, where the
//   iteration has no good start) the result is only an approximation, but always finite; the
//   centre itself gives lat = 0, lon = 0, h = -a.
// Round trip with geodetic_to_ecef() is exact to 1e-6 m from -10 km to 1000 km at every latitude.
Geodetic ecef_to_geodetic(const Planet& planet, const Eigen::Vector3d& r_ecef);

// The height alone, to the same round-off (~1e-9 m) as ecef_to_geodetic gives it: one pass of the
// iteration is enough for it, and no arctangent.
double ecef_to_height(const Planet& planet, const Eigen::Vector3d& r_ecef);

// PASSIVE rotation from ECEF to local NED at geodetic (lat, lon) [rad]:
// v_ned = ecef2ned(lat, lon) * v_ecef. Its transpose turns NED components into ECEF ones.
Eigen::Matrix3d ecef2ned(double lat, double lon);

// ecef_to_geodetic and ecef2ned of its result at once, for a stage that needs the local axes: the
// sines and cosines come from the geometry (the normal's direction, y/r and x/r), not from sin and
// cos of the angles, which saves four trigonometric calls; they agree to a few ulp.
struct GeodeticFrame {
    Geodetic geo{0.0, 0.0, 0.0};
    double sin_lat = 0.0, cos_lat = 1.0, sin_lon = 0.0, cos_lon = 1.0;
    Eigen::Matrix3d ecef2ned = Eigen::Matrix3d::Identity();
};
// With `angles` false, lat and lon are left 0 (the axes and the height do not need them): two
// arctangents fewer for a stage that reads neither.
// The out-parameter form fills a frame that lives on (a simulation's, written at every stage).
void geodetic_frame(const Planet& planet, const Eigen::Vector3d& r_ecef, bool angles, GeodeticFrame& out);
inline GeodeticFrame geodetic_frame(const Planet& planet, const Eigen::Vector3d& r_ecef, bool angles = true)
{
    GeodeticFrame f;
    geodetic_frame(planet, r_ecef, angles, f);
    return f;
}

} // namespace kestrel
