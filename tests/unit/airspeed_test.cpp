// Calibrated airspeed from impact pressure.
#include "atmosphere/airspeed.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using kestrel::StandardAtmosphere1976;

TEST_CASE("calibrated airspeed equals true airspeed in sea-level standard air", "[airspeed]")
{
    const StandardAtmosphere1976 atm;
    const auto air = atm.at_geometric_height(0.0);
    for (double tas : {10.0, 50.0, 120.0, 250.0}) {
        const double cas = kestrel::calibrated_airspeed(tas / air.speed_of_sound, air.pressure);
        CHECK(cas == Approx(tas).epsilon(1e-6));
    }
}

TEST_CASE("calibrated airspeed at altitude lies just above the equivalent airspeed", "[airspeed]")
{
    // 124 KTAS at 8000 ft (the C172S cruise): EAS = TAS·sqrt(σ) ≈ 109.9 kt; compressibility adds a little.
    const StandardAtmosphere1976 atm;
    const auto air = atm.at_geometric_height(8000 * 0.3048);
    const double kt = 1852.0 / 3600.0;
    const double tas = 124 * kt;
    const double cas = kestrel::calibrated_airspeed(tas / air.speed_of_sound, air.pressure);
    const double eas = tas * std::sqrt(air.density / StandardAtmosphere1976::sea_level_density);
    CHECK(eas / kt == Approx(109.9).margin(0.2));
    CHECK(cas > eas);
    CHECK(cas / kt == Approx(110.2).margin(0.3));
}

TEST_CASE("the impact pressure is continuous at Mach 1 where Rayleigh's pitot formula takes over", "[airspeed]")
{
    const double below = kestrel::impact_pressure(1.0 - 1e-9, 50000.0);
    const double above = kestrel::impact_pressure(1.0 + 1e-9, 50000.0);
    CHECK(above == Approx(below).epsilon(1e-6));
}

TEST_CASE("y^(2/7) of the calibrated airspeed is within 2 ulp of pow on [1, 2] and is pow elsewhere", "[airspeed]")
{
    double worst_ulp = 0.0;
    for (int i = 0; i <= 200000; ++i) {
        const double y = 1.0 + i / 200000.0;
        const double exact = std::pow(y, 2.0 / 7.0);
        const double ulp = std::nextafter(exact, 2.0) - exact;
        worst_ulp = std::max(worst_ulp, std::abs(kestrel::pow_two_sevenths(y) - exact) / ulp);
    }
    CHECK(worst_ulp <= 2.0);
    for (double y : {0.0, 0.5, std::nextafter(1.0, 0.0), std::nextafter(2.0, 3.0), 7.0, 1e6})
        CHECK(kestrel::pow_two_sevenths(y) == std::pow(y, 2.0 / 7.0));
}
