#include "xml/units.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>

using namespace kestrel;

namespace {

// The SI scale of a unit string, failing the test if it does not parse.
Unit unit(const std::string& text)
{
    std::string why;
    const auto u = parse_unit(text, &why);
    INFO(text << ": " << why);
    REQUIRE(u.has_value());
    return *u;
}

std::string error_for_unit(const std::string& text)
{
    std::string why;
    CHECK_FALSE(parse_unit(text, &why).has_value());
    return why;
}

std::string error_for_quantity(const std::string& text)
{
    std::string why;
    CHECK_FALSE(parse_quantity(text, &why).has_value());
    return why;
}

void check_unit(const std::string& text, double scale, Dimension d)
{
    const Unit u = unit(text);
    INFO(text);
    CHECK(u.scale == Approx(scale).epsilon(1e-14));
    CHECK(u.offset == 0.0);
    CHECK(u.dim == d);
}

constexpr double pi = std::numbers::pi;

} // namespace

TEST_CASE("every listed unit name has its exact SI factor and dimension", "[units]")
{
    check_unit("m", 1.0, dim::length);
    check_unit("km", 1000.0, dim::length);
    check_unit("cm", 0.01, dim::length);
    check_unit("mm", 0.001, dim::length);
    check_unit("ft", 0.3048, dim::length);
    check_unit("in", 0.0254, dim::length);
    check_unit("nmi", 1852.0, dim::length);
    check_unit("mi", 1609.344, dim::length);
    check_unit("kg", 1.0, dim::mass);
    check_unit("g", 1e-3, dim::mass);
    check_unit("slug", 14.59390294, dim::mass);
    check_unit("lbm", 0.45359237, dim::mass);
    check_unit("lb", 0.45359237, dim::mass);
    check_unit("s", 1.0, dim::time);
    check_unit("min", 60.0, dim::time);
    check_unit("h", 3600.0, dim::time);
    check_unit("N", 1.0, dim::force);
    check_unit("kN", 1000.0, dim::force);
    check_unit("lbf", 4.4482216152605, dim::force);
    check_unit("Pa", 1.0, dim::pressure);
    check_unit("hPa", 100.0, dim::pressure);
    check_unit("kPa", 1000.0, dim::pressure);
    check_unit("mbar", 100.0, dim::pressure);
    check_unit("psf", 4.4482216152605 / (0.3048 * 0.3048), dim::pressure);
    check_unit("psi", 4.4482216152605 / (0.0254 * 0.0254), dim::pressure);
    check_unit("inHg", 3386.389, dim::pressure);
    check_unit("K", 1.0, dim::temperature);
    check_unit("degR", 5.0 / 9.0, dim::temperature);
    check_unit("rad", 1.0, dim::angle);
    check_unit("deg", pi / 180.0, dim::angle);
    check_unit("rpm", 2.0 * pi / 60.0, dim::angular_velocity);
    check_unit("Hz", 1.0, dim::frequency);
    check_unit("kt", 1852.0 / 3600.0, dim::velocity);
    check_unit("mph", 1609.344 / 3600.0, dim::velocity);
    check_unit("kph", 1000.0 / 3600.0, dim::velocity);
    check_unit("J", 1.0, dim::energy);
    check_unit("W", 1.0, dim::power);
    check_unit("hp", 745.69987158227, dim::power);
    check_unit("kW", 1e3, dim::power);
    check_unit("l", 1e-3, dim::volume);
    check_unit("gal", 3.785411784e-3, dim::volume);
    check_unit("%", 0.01, dim::none);
    check_unit("nd", 1.0, dim::none);
    check_unit("", 1.0, dim::none);
    check_unit("1", 1.0, dim::none);
}

TEST_CASE("every known unit name parses on its own", "[units]")
{
    const auto names = known_unit_names();
    REQUIRE(names.size() >= 40);
    for (const auto name : names)
        CHECK(parse_unit(name).has_value());
}

TEST_CASE("a knot is 1852 m per hour", "[units]")
{
    CHECK(unit("kt").scale == Approx(unit("nmi/h").scale).epsilon(1e-15));
    CHECK(unit("nmi/h").scale * 3600.0 == Approx(1852.0).epsilon(1e-15));
    CHECK(unit("kt").dim == unit("m/s").dim);
}

TEST_CASE("compound units multiply their factors and add their dimensions", "[units]")
{
    check_unit("kg*m2", 1.0, dim::inertia);
    check_unit("slug*ft2", 14.59390294 * 0.3048 * 0.3048, dim::inertia);
    check_unit("ft/s", 0.3048, dim::velocity);
    check_unit("ft/s2", 0.3048, dim::acceleration);
    check_unit("lbf/ft2", 4.4482216152605 / (0.3048 * 0.3048), dim::pressure);
    check_unit("ft*lbf", 0.3048 * 4.4482216152605, dim::moment);
    check_unit("deg/s", pi / 180.0, dim::angular_velocity);
    check_unit("deg/s2", pi / 180.0, dim::angular_acceleration);
    check_unit("slug/ft3", 14.59390294 / (0.3048 * 0.3048 * 0.3048), dim::density);
    check_unit("ft/min", 0.3048 / 60.0, dim::velocity);
    check_unit("1/s", 1.0, dim::frequency);
    check_unit("kg/m^3", 1.0, dim::density);
    check_unit("m2", 1.0, dim::area);
    check_unit("m^2", 1.0, dim::area);
    check_unit("s^-1", 1.0, dim::frequency);
    check_unit("km/h", 1000.0 / 3600.0, dim::velocity);
    check_unit("kg/s", 1.0, dim::mass_flow);
    check_unit("Pa*s", 1.0, dim::dynamic_viscosity);
    check_unit("m2/s", 1.0, dim::kinematic_viscosity);
    check_unit(" ft / s ", 0.3048, dim::velocity);
}

TEST_CASE("a newton is a kilogram metre per second squared", "[units]")
{
    CHECK(unit("kg*m/s2").dim == unit("N").dim);
    CHECK(dim::force == dim::mass * dim::acceleration);
    CHECK(dim::pressure == dim::force / dim::area);
    CHECK(unit("lbf").scale == Approx(unit("slug*ft/s2").scale).epsilon(1e-9));
}

TEST_CASE("everything after the first slash is in the denominator", "[units]")
{
    // a*b/c*d means a*b/(c*d), and a/b/c means a/(b*c).
    check_unit("lbf*ft/s*deg", 4.4482216152605 * 0.3048 / (pi / 180.0),
               Dimension{2, 1, -3, 0, -1});
    check_unit("m/s/s", 1.0, dim::acceleration);
}

TEST_CASE("an angle is not a length, so deg where m is expected is a dimension mismatch", "[units]")
{
    CHECK_FALSE(unit("deg").dim == dim::length);
    CHECK_FALSE(unit("deg/s").dim == dim::frequency);
    CHECK(unit("rad/s").dim == dim::angular_velocity);
    CHECK_FALSE(unit("lbf").dim == dim::mass);
}

TEST_CASE("dimensions describe themselves in words or base units", "[units]")
{
    CHECK(describe(dim::length) == "length");
    CHECK(describe(dim::velocity) == "velocity");
    CHECK(describe(dim::force) == "force");
    CHECK(describe(dim::pressure) == "pressure");
    CHECK(describe(dim::angle) == "angle");
    CHECK(describe(dim::angular_velocity) == "angular velocity");
    CHECK(describe(dim::none) == "dimensionless");
    CHECK(describe(Dimension{2, 1, -2, 0, -1}) == "m^2*kg/s^2*rad");
    CHECK(describe(Dimension{0, 0, -2}) == "1/s^2");
    CHECK(describe(Dimension{4}) == "m^4");
}

TEST_CASE("temperature offsets convert absolute temperatures and round-trip", "[units]")
{
    const Unit c = unit("degC");
    CHECK(to_si(15.0, c) == Approx(288.15));
    CHECK(c.dim == dim::temperature);
    const Unit f = unit("degF");
    CHECK(to_si(32.0, f) == Approx(273.15).epsilon(1e-14));
    CHECK(to_si(-459.67, f) == Approx(0.0).margin(1e-12));
    CHECK(to_si(212.0, f) == Approx(373.15).epsilon(1e-14));
    CHECK(from_si(288.15, c) == Approx(15.0));
    CHECK(from_si(to_si(59.0, f), f) == Approx(59.0).epsilon(1e-14));
    CHECK(from_si(1852.0 / 3600.0, unit("kt")) == Approx(1.0).epsilon(1e-15));
    CHECK(unit("degR").offset == 0.0);
}

TEST_CASE("offset temperature units are rejected inside a compound unit", "[units]")
{
    CHECK_THAT(error_for_unit("degC/s"), Catch::Contains("'degC' has an offset"));
    CHECK_THAT(error_for_unit("1/degF"), Catch::Contains("'degF' has an offset"));
    CHECK_THAT(error_for_unit("degC2"), Catch::Contains("'degC' has an offset"));
    CHECK(unit("K/s").dim == Dimension{0, 0, -1, 1});
}

TEST_CASE("an unknown unit is reported with the closest known name", "[units]")
{
    CHECK(error_for_unit("fot/s") == "unknown unit 'fot' in 'fot/s'; did you mean 'ft'?");
    CHECK_THAT(error_for_unit("FT"), Catch::EndsWith("did you mean 'ft'?"));
    CHECK_THAT(error_for_unit("slugs*ft2"), Catch::EndsWith("did you mean 'slug'?"));
    CHECK_THAT(error_for_unit("lbs"), Catch::EndsWith("did you mean 'lbm' or 'lb' or 'lbf'?"));
    CHECK_THAT(error_for_unit("dge"), Catch::Contains("unknown unit 'dge'"));
    CHECK(error_for_unit("zzzzzzzz") == "unknown unit 'zzzzzzzz' in 'zzzzzzzz'");
    CHECK_FALSE(parse_unit("fot").has_value()); // no message requested: must not crash
}

TEST_CASE("malformed unit strings are rejected", "[units]")
{
    CHECK_THAT(error_for_unit("ft//s"), Catch::Contains("missing unit factor"));
    CHECK_THAT(error_for_unit("/s"), Catch::Contains("missing unit factor"));
    CHECK_THAT(error_for_unit("ft*"), Catch::Contains("missing unit factor"));
    CHECK_THAT(error_for_unit("ft^"), Catch::Contains("malformed unit factor 'ft^'"));
    CHECK_THAT(error_for_unit("m0"), Catch::Contains("malformed unit factor"));
    CHECK_THAT(error_for_unit("2"), Catch::Contains("malformed unit factor"));
    CHECK_THAT(error_for_unit("ft.s"), Catch::Contains("malformed unit factor"));
    CHECK_THAT(error_for_unit("m-1"), Catch::Contains("malformed unit factor"));
}

TEST_CASE("a quantity string is a number and an optional unit, converted to SI", "[units]")
{
    const auto q = parse_quantity("55 kt");
    REQUIRE(q);
    CHECK(q->value_si == Approx(55.0 * 1852.0 / 3600.0));
    CHECK(q->dim == dim::velocity);

    const auto k = parse_quantity("-3.2e4 N/m");
    REQUIRE(k);
    CHECK(k->value_si == Approx(-3.2e4));
    CHECK(k->dim == (Dimension{0, 1, -2}));

    const auto bare = parse_quantity("30000");
    REQUIRE(bare);
    CHECK(bare->value_si == 30000.0);
    CHECK(bare->dim == dim::none);

    const auto attached = parse_quantity("  +12.5ft  ");
    REQUIRE(attached);
    CHECK(attached->value_si == Approx(12.5 * 0.3048));

    const auto temp = parse_quantity("15 degC");
    REQUIRE(temp);
    CHECK(temp->value_si == Approx(288.15));

    const auto pct = parse_quantity("10 %");
    REQUIRE(pct);
    CHECK(pct->value_si == Approx(0.1));
}

TEST_CASE("malformed quantity strings are rejected with a reason", "[units]")
{
    CHECK_THAT(error_for_quantity("12..3 ft"), Catch::Contains("malformed number '12..3'"));
    CHECK_THAT(error_for_quantity("ft"), Catch::Contains("malformed number"));
    CHECK_THAT(error_for_quantity("3 ftt"), Catch::Contains("unknown unit 'ftt'") &&
                                                Catch::EndsWith("did you mean 'ft'?"));
    CHECK_THAT(error_for_quantity(""), Catch::Contains("empty quantity"));
    CHECK_THAT(error_for_quantity("+-3 m"), Catch::Contains("malformed number"));
    CHECK_THAT(error_for_quantity("1e999 m"), Catch::Contains("out of range"));
    CHECK_THAT(error_for_quantity("inf m"), Catch::Contains("not finite"));
    CHECK_THAT(error_for_quantity("nan"), Catch::Contains("not finite"));
    CHECK_THAT(error_for_quantity("3,5 m"), Catch::Contains("malformed number '3,5'"));
    CHECK_FALSE(parse_quantity("12..3 ft").has_value()); // no message requested: must not crash
}
