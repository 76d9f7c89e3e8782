// Earth model: geodetic conversion (section 1.4.2), local NED frame, gravitation.
#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "earth/geodetic.h"
#include "earth/gravity.h"
#include "earth/planet.h"

using namespace kestrel;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;
constexpr double ft = 0.3048;   // exactly

// The spherical planet of NASA check cases 4 and 5.
Planet nasa_sphere() { return make_sphere(6371007.1809, 7.292115e-5, 3.986004418e14, GravityModel::central); }

// Latitudes -90..90 deg every 0.5 deg, plus exactly +-pi/2 rad.
template <class F>
void for_each_latitude(F&& f)
{
    for (int k = -180; k <= 180; ++k)
        f(0.5 * k * deg);
    f(pi / 2);
    f(-pi / 2);
}

constexpr std::initializer_list<double> longitudes_deg = {-180.0, -179.5, -135.0, -90.25, -45.0, -0.5,
                                                          0.0, 30.0, 89.75, 90.5, 135.7, 180.0};
constexpr std::initializer_list<double> heights_m = {-10000.0, -1000.0, 0.0, 9144.0, 100000.0,
                                                     500000.0, 1000000.0};

double angle_difference(double a, double b) { return std::remainder(a - b, 2.0 * pi); }

// Geodetic -> ECEF -> geodetic -> ECEF; returns the worst of the position and height errors [m].
double round_trip_error(const Planet& planet, const Geodetic& g, Geodetic* back = nullptr)
{
    const Eigen::Vector3d r1 = geodetic_to_ecef(planet, g);
    const Geodetic g2 = ecef_to_geodetic(planet, r1);
    const Eigen::Vector3d r2 = geodetic_to_ecef(planet, g2);
    if (back)
        *back = g2;
    return std::max((r2 - r1).norm(), std::abs(g2.h - g.h));
}

} // namespace

TEST_CASE("geodetic round trip holds to a micrometre at every latitude including the poles", "[earth][geodetic]")
{
    const Planet planet = wgs84();
    double worst = 0.0;
    double worst_lat_arc = 0.0;
    for_each_latitude([&](double lat) {
        for (double lon_deg : longitudes_deg)
            for (double h : heights_m) {
                const Geodetic g{lat, lon_deg * deg, h};
                Geodetic back{};
                const double err = round_trip_error(planet, g, &back);
                INFO("lat " << lat / deg << " deg, lon " << lon_deg << " deg, h " << h << " m");
                REQUIRE(std::isfinite(back.lat));
                REQUIRE(std::isfinite(back.lon));
                REQUIRE(std::isfinite(back.h));
                worst = std::max(worst, err);
                // The latitude itself comes back, as an arc on the meridian.
                worst_lat_arc = std::max(worst_lat_arc, std::abs(back.lat - lat) * (planet.a + h));
            }
    });
    INFO("worst round-trip error " << worst << " m, worst latitude arc " << worst_lat_arc << " m");
    CHECK(worst < 1e-6);
    CHECK(worst_lat_arc < 1e-6);
}

TEST_CASE("poles map to exactly plus or minus 90 deg latitude with the right height", "[earth][geodetic]")
{
    const Planet planet = wgs84();
    for (double h : heights_m) {
        const Geodetic north = ecef_to_geodetic(planet, Eigen::Vector3d(0.0, 0.0, planet.b + h));
        const Geodetic south = ecef_to_geodetic(planet, Eigen::Vector3d(0.0, 0.0, -(planet.b + h)));
        CHECK(north.lat == pi / 2);
        CHECK(south.lat == -pi / 2);
        CHECK(north.h == Approx(h).margin(1e-6));
        CHECK(south.h == Approx(h).margin(1e-6));
        CHECK(north.lon == 0.0);
    }
}

TEST_CASE("longitude keeps its quadrant beyond 90 deg east and west (atan2, erratum of eq. 1.27)", "[earth][geodetic]")
{
    const Planet planet = wgs84();
    for (double lon_deg : {10.0, 100.0, 170.0, -10.0, -100.0, -170.0, 180.0}) {
        const Eigen::Vector3d r = geodetic_to_ecef(planet, {30.0 * deg, lon_deg * deg, 1000.0});
        const Geodetic g = ecef_to_geodetic(planet, r);
        INFO("lon " << lon_deg << " deg");
        CHECK(std::abs(angle_difference(g.lon, lon_deg * deg)) < 1e-14);
        CHECK(g.lon > -pi);
        CHECK(g.lon <= pi);
        // The printed arctan(y/x) would fold the western/eastern back half onto the front one.
        if (std::abs(lon_deg) > 90.0)
            CHECK(std::abs(angle_difference(std::atan(r.y() / r.x()), lon_deg * deg)) > 1.0);
    }
}

TEST_CASE("geodetic round trip on a sphere is exact and the latitude is geocentric", "[earth][geodetic]")
{
    const Planet planet = nasa_sphere();
    double worst = 0.0;
    for_each_latitude([&](double lat) {
        for (double lon_deg : longitudes_deg)
            for (double h : heights_m)
                worst = std::max(worst, round_trip_error(planet, {lat, lon_deg * deg, h}));
    });
    CHECK(worst < 1e-6);

    const Eigen::Vector3d r(3.0e6, -4.0e6, 5.0e6);
    const Geodetic g = ecef_to_geodetic(planet, r);
    CHECK(g.lat == Approx(std::atan2(5.0e6, 5.0e6)).epsilon(1e-15));
    CHECK(g.h == Approx(r.norm() - planet.a).epsilon(1e-15));
}

TEST_CASE("the Earth's centre and the deep interior give finite geodetic coordinates", "[earth][geodetic]")
{
    for (const Planet& planet : {wgs84(), nasa_sphere()}) {
        const Geodetic c = ecef_to_geodetic(planet, Eigen::Vector3d::Zero());
        CHECK(std::isfinite(c.lat));
        CHECK(std::isfinite(c.lon));
        CHECK(c.h == Approx(-planet.a));
        for (double x : {0.0, 1.0, 1e3, 3e4, 4.3e4, 6e4, 1e5})
            for (double z : {0.0, -1.0, 1e3, 4.3e4, 1e5}) {
                const Geodetic g = ecef_to_geodetic(planet, Eigen::Vector3d(x, 0.5 * x, z));
                INFO("x " << x << " z " << z);
                CHECK(std::isfinite(g.lat));
                CHECK(std::isfinite(g.lon));
                CHECK(std::isfinite(g.h));
                CHECK(g.h < 0.0);
            }
    }
}

TEST_CASE("WGS-84 derived constants match the published polar radius and eccentricity", "[earth][planet]")
{
    const Planet p = wgs84();
    CHECK(p.b == Approx(6356752.3142).margin(1e-4));
    CHECK(p.e2 == Approx(6.69437999014e-3).epsilon(1e-11));
    CHECK(p.ep2 == Approx(6.73949674228e-3).epsilon(1e-11));
    CHECK(p.E2 == Approx(p.a * p.a - p.b * p.b).epsilon(1e-9));
    CHECK(p.gravity == GravityModel::j2);
    CHECK_FALSE(p.sphere);
    CHECK(nasa_sphere().sphere);
}

TEST_CASE("planet construction rejects non-physical parameters", "[earth][planet]")
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const auto g = GravityModel::central;
    CHECK_THROWS_AS(make_ellipsoid(0.0, 0.0, 0.0, 1.0, 0.0, g), std::invalid_argument);
    CHECK_THROWS_AS(make_ellipsoid(-1.0, 0.0, 0.0, 1.0, 0.0, g), std::invalid_argument);
    CHECK_THROWS_AS(make_ellipsoid(1.0, -0.1, 0.0, 1.0, 0.0, g), std::invalid_argument);
    CHECK_THROWS_AS(make_ellipsoid(1.0, 1.0, 0.0, 1.0, 0.0, g), std::invalid_argument);
    CHECK_THROWS_AS(make_ellipsoid(1.0, 0.0, 0.0, -1.0, 0.0, g), std::invalid_argument);
    CHECK_THROWS_AS(make_ellipsoid(nan, 0.0, 0.0, 1.0, 0.0, g), std::invalid_argument);
    CHECK_THROWS_AS(make_ellipsoid(1.0, 0.0, inf, 1.0, 0.0, g), std::invalid_argument);
    CHECK_THROWS_AS(make_ellipsoid(1.0, 0.0, 0.0, 1.0, nan, g), std::invalid_argument);
    CHECK_THROWS_AS(make_sphere(inf, 0.0, 1.0, g), std::invalid_argument);
    CHECK_THROWS_WITH(make_ellipsoid(1.0, 1.5, 0.0, 1.0, 0.0, g), Catch::Contains("flattening"));
    CHECK_NOTHROW(make_sphere(1.0, 0.0, 0.0, g));   // no rotation, no gravity: allowed
}

TEST_CASE("J2 gravitation at 30000 ft over lat 0 lon 0 equals the NASA check-case value", "[earth][gravity]")
{
    const Planet planet = wgs84();
    const Eigen::Vector3d r = geodetic_to_ecef(planet, {0.0, 0.0, 30000.0 * ft});
    const Eigen::Vector3d g = gravitation_ecef(planet, r);
    CHECK(std::abs(g.norm() / ft - 32.1065360) < 1e-7);
    // On the equator it points at the centre (no z component) and J2 strengthens it.
    CHECK(g.y() == 0.0);
    CHECK(g.z() == 0.0);
    CHECK(g.x() < -planet.mu / r.squaredNorm());
}

TEST_CASE("central gravitation on the sphere planet is mu/r^2 towards the centre", "[earth][gravity]")
{
    const Planet planet = nasa_sphere();
    for (const Eigen::Vector3d& r : {Eigen::Vector3d(planet.a + 9144.0, 0.0, 0.0),
                                     Eigen::Vector3d(1.0e6, -5.0e6, 4.0e6), Eigen::Vector3d(0.0, 0.0, -7.0e6)}) {
        const Eigen::Vector3d g = gravitation_ecef(planet, r);
        CHECK(g.norm() == Approx(planet.mu / r.squaredNorm()).epsilon(1e-15));
        CHECK((g.normalized() + r.normalized()).norm() < 1e-15);
    }
}

TEST_CASE("J2 gravitation is the gradient of the J2 potential", "[earth][gravity]")
{
    // U = mu/r [1 - J2 (a/r)^2 (3 sin^2(psi) - 1)/2], psi geocentric latitude.
    const Planet planet = wgs84();
    const auto potential = [&](const Eigen::Vector3d& r) {
        const double n = r.norm();
        const double s = r.z() / n;
        return planet.mu / n * (1.0 - planet.j2 * (planet.a / n) * (planet.a / n) * 0.5 * (3.0 * s * s - 1.0));
    };
    for (const Eigen::Vector3d& r : {Eigen::Vector3d(6.4e6, 0.0, 0.0), Eigen::Vector3d(3.0e6, -2.0e6, 5.3e6),
                                     Eigen::Vector3d(0.0, 0.0, 6.36e6), Eigen::Vector3d(-4.1e6, 4.2e6, -2.9e6)}) {
        Eigen::Vector3d grad;
        const double step = 10.0;   // central difference, error ~ step^2 * U''' ~ 1e-10 relative
        for (int i = 0; i < 3; ++i) {
            Eigen::Vector3d d = Eigen::Vector3d::Zero();
            d[i] = step;
            grad[i] = (potential(r + d) - potential(r - d)) / (2.0 * step);
        }
        const Eigen::Vector3d g = gravitation_ecef(planet, r);
        CHECK((g - grad).norm() < 1e-8 * g.norm());
        // J2 does matter at this level: the central field alone fails the same check.
        const Eigen::Vector3d central = -planet.mu / std::pow(r.norm(), 3) * r;
        CHECK((central - grad).norm() > 1e-4 * g.norm());
    }
}

TEST_CASE("gravitation vanishes without mass and at the centre", "[earth][gravity]")
{
    const Planet massless = make_ellipsoid(6378137.0, 1.0 / 298.257223563, 0.0, 0.0, 1e-3, GravityModel::j2);
    CHECK(gravitation_ecef(massless, Eigen::Vector3d(7e6, 0.0, 0.0)) == Eigen::Vector3d::Zero());
    CHECK(gravitation_ecef(wgs84(), Eigen::Vector3d::Zero()) == Eigen::Vector3d::Zero());
    CHECK(gravitation_ecef(nasa_sphere(), Eigen::Vector3d::Zero()) == Eigen::Vector3d::Zero());
}

TEST_CASE("ecef2ned turns ECEF components into local north-east-down at known points", "[earth][ned]")
{
    using V = Eigen::Vector3d;
    const auto close = [](const V& a, const V& b) { return (a - b).norm() < 1e-15; };
    {   // lat 0, lon 0: north = +z, east = +y, down = -x
        const Eigen::Matrix3d m = ecef2ned(0.0, 0.0);
        CHECK(close(m * V(0, 0, 1), V(1, 0, 0)));
        CHECK(close(m * V(0, 1, 0), V(0, 1, 0)));
        CHECK(close(m * V(-1, 0, 0), V(0, 0, 1)));
    }
    {   // lat 0, lon 90 E: north = +z, east = -x, down = -y
        const Eigen::Matrix3d m = ecef2ned(0.0, pi / 2);
        CHECK(close(m * V(0, 0, 1), V(1, 0, 0)));
        CHECK(close(m * V(-1, 0, 0), V(0, 1, 0)));
        CHECK(close(m * V(0, -1, 0), V(0, 0, 1)));
    }
    {   // North pole, lon 0: down = -z, north = -x (towards lon 180), east = +y
        const Eigen::Matrix3d m = ecef2ned(pi / 2, 0.0);
        CHECK(close(m * V(0, 0, -1), V(0, 0, 1)));
        CHECK(close(m * V(-1, 0, 0), V(1, 0, 0)));
        CHECK(close(m * V(0, 1, 0), V(0, 1, 0)));
    }
    {   // Down is minus the ellipsoid normal: the ECEF offset of a point 1 m below, at any place.
        const Planet planet = wgs84();
        const Geodetic g{0.7, -2.1, 500.0};
        const V down_ecef = geodetic_to_ecef(planet, {g.lat, g.lon, g.h - 1.0}) - geodetic_to_ecef(planet, g);
        CHECK((ecef2ned(g.lat, g.lon) * down_ecef - V(0, 0, 1)).norm() < 1e-8);
    }
}

TEST_CASE("ecef2ned is a proper rotation at every latitude and longitude", "[earth][ned]")
{
    for_each_latitude([](double lat) {
        for (double lon_deg : longitudes_deg) {
            const Eigen::Matrix3d m = ecef2ned(lat, lon_deg * deg);
            CHECK((m * m.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-15);
            CHECK(m.determinant() == Approx(1.0).epsilon(1e-15));
        }
    });
}

TEST_CASE("ecef_to_height gives the geodetic height to round-off at every latitude from -10 km to 1000 km",
          "[earth][geodetic]")
{
    for (const Planet& planet : {wgs84(), nasa_sphere()}) {
        double worst = 0.0, worst_vs_geodetic = 0.0;
        for_each_latitude([&](double lat) {
            for (double lon_deg : longitudes_deg)
                for (double h : heights_m) {
                    const Eigen::Vector3d r = geodetic_to_ecef(planet, {lat, lon_deg * deg, h});
                    const double height = ecef_to_height(planet, r);
                    worst = std::max(worst, std::abs(height - h));
                    worst_vs_geodetic = std::max(worst_vs_geodetic, std::abs(height - ecef_to_geodetic(planet, r).h));
                }
        });
        INFO("worst height error " << worst << " m, worst difference from ecef_to_geodetic " << worst_vs_geodetic << " m");
        // A few ulp of 6.4e6 m: the round-off of the ECEF coordinates themselves.
        CHECK(worst < 1e-8);
        CHECK(worst_vs_geodetic < 1e-8);
    }
}

TEST_CASE("geodetic_frame is ecef_to_geodetic with ecef2ned of its result, without trigonometric calls",
          "[earth][geodetic][ned]")
{
    for (const Planet& planet : {wgs84(), nasa_sphere()}) {
        double worst = 0.0;
        for_each_latitude([&](double lat) {
            for (double lon_deg : longitudes_deg)
                for (double h : heights_m) {
                    const Eigen::Vector3d r = geodetic_to_ecef(planet, {lat, lon_deg * deg, h});
                    const Geodetic g = ecef_to_geodetic(planet, r);
                    const GeodeticFrame f = geodetic_frame(planet, r);
                    REQUIRE(f.geo.lat == g.lat);
                    REQUIRE(f.geo.lon == g.lon);
                    REQUIRE(f.geo.h == g.h);
                    worst = std::max(worst, (f.ecef2ned - ecef2ned(g.lat, g.lon)).cwiseAbs().maxCoeff());
                }
        });
        INFO("worst element difference " << worst);
        CHECK(worst < 1e-15);
    }
    // The centre and the poles keep ecef_to_geodetic's conventions.
    const Planet planet = wgs84();
    const GeodeticFrame centre = geodetic_frame(planet, Eigen::Vector3d::Zero());
    CHECK((centre.ecef2ned - ecef2ned(0.0, 0.0)).norm() == 0.0);
    const GeodeticFrame pole = geodetic_frame(planet, Eigen::Vector3d(0.0, 0.0, planet.b + 100.0));
    CHECK(pole.geo.lat == pi / 2);
    CHECK((pole.ecef2ned - ecef2ned(pi / 2, 0.0)).norm() < 1e-16);
}
