#include "math/table.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

using namespace kestrel;

namespace {

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();
constexpr double inf_value = std::numeric_limits<double>::infinity();

// Bilinear and trilinear functions that linear interpolation must reproduce exactly.
double bilinear(double x, double y) { return 1.0 + 2.0 * x - 3.0 * y + 0.5 * x * y; }
double trilinear(double x, double y, double z)
{
    return 0.25 + x - 2.0 * y + 3.0 * z + 0.5 * x * y - 0.25 * y * z + 0.125 * x * z + x * y * z;
}

const std::vector<double> xs{-2.0, -0.5, 0.0, 1.0, 4.0};
const std::vector<double> ys{0.0, 0.1, 0.3, 0.7};
const std::vector<double> zs{-1.0, 2.0, 3.0};

Table2D make_2d()
{
    std::vector<double> v;
    for (double x : xs)
        for (double y : ys)
            v.push_back(bilinear(x, y));
    return Table2D(xs, ys, v);
}

Table3D make_3d()
{
    std::vector<double> v;
    for (double x : xs)
        for (double y : ys)
            for (double z : zs)
                v.push_back(trilinear(x, y, z));
    return Table3D(xs, ys, zs, v);
}

template <class F>
std::string message_of(F&& make)
{
    try {
        make();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    FAIL("expected std::invalid_argument");
    return {};
}

} // namespace

TEST_CASE("a 1-D table is exact at breakpoints and linear between them", "[table]")
{
    const Table1D t({0.0, 1.0, 3.0}, {10.0, 20.0, -20.0});
    TableHint h = 0;
    CHECK(t(0.0, h) == 10.0);
    CHECK(t(1.0, h) == 20.0);
    CHECK(t(3.0, h) == -20.0);
    CHECK(t(0.25, h) == Approx(12.5));
    CHECK(t(2.0, h) == Approx(0.0).margin(1e-12));
    CHECK(t(2.5, h) == Approx(-10.0));
    CHECK(t.size() == 3);
    CHECK(t.x()[1] == 1.0);
    CHECK(t.y()[2] == -20.0);
}

TEST_CASE("a table clamps at its ends instead of extrapolating", "[table]")
{
    const Table1D t({0.0, 1.0, 3.0}, {10.0, 20.0, -20.0});
    TableHint h = 0;
    CHECK(t(-5.0, h) == 10.0);
    CHECK(t(100.0, h) == -20.0);
    CHECK(t(-inf_value, h) == 10.0);
    CHECK(t(inf_value, h) == -20.0);

    const Table2D t2 = make_2d();
    TableHint hx = 0, hy = 0;
    CHECK(t2(-10.0, 5.0, hx, hy) == bilinear(-2.0, 0.7));
    CHECK(t2(10.0, -5.0, hx, hy) == bilinear(4.0, 0.0));
    CHECK(t2(0.5, 9.0, hx, hy) == Approx(bilinear(0.5, 0.7)));

    const Table3D t3 = make_3d();
    TableHint a = 0, b = 0, c = 0;
    CHECK(t3(99.0, -99.0, 99.0, a, b, c) == trilinear(4.0, 0.0, 3.0));
}

TEST_CASE("a single-breakpoint table is a constant", "[table]")
{
    const Table1D t({2.0}, {7.5});
    TableHint h = 0;
    CHECK(t(-1e9, h) == 7.5);
    CHECK(t(2.0, h) == 7.5);
    CHECK(t(1e9, h) == 7.5);

    // A single breakpoint on one axis of a 2-D table leaves a 1-D table along the other.
    const Table2D t2({5.0}, {0.0, 1.0}, {1.0, 3.0});
    TableHint hx = 0, hy = 0;
    CHECK(t2(-3.0, 0.5, hx, hy) == Approx(2.0));
    CHECK(t2(8.0, 1.0, hx, hy) == 3.0);
}

TEST_CASE("a 2-D table reproduces a bilinear function exactly", "[table]")
{
    const Table2D t = make_2d();
    TableHint hx = 0, hy = 0;
    for (double x : xs)
        for (double y : ys)
            CHECK(t(x, y, hx, hy) == bilinear(x, y));
    for (double x = -2.0; x <= 4.0; x += 0.37)
        for (double y = 0.0; y <= 0.7; y += 0.043)
            CHECK(t(x, y, hx, hy) == Approx(bilinear(x, y)).margin(1e-12));
    CHECK(t.at(1, 2) == bilinear(-0.5, 0.3));
}

TEST_CASE("a 3-D table reproduces a trilinear function exactly", "[table]")
{
    const Table3D t = make_3d();
    TableHint hx = 0, hy = 0, hz = 0;
    for (double x : xs)
        for (double y : ys)
            for (double z : zs)
                CHECK(t(x, y, z, hx, hy, hz) == trilinear(x, y, z));
    for (double x = -2.0; x <= 4.0; x += 0.53)
        for (double y = 0.0; y <= 0.7; y += 0.061)
            for (double z = -1.0; z <= 3.0; z += 0.29)
                CHECK(t(x, y, z, hx, hy, hz) == Approx(trilinear(x, y, z)).margin(1e-12));
    CHECK(t.at(4, 3, 2) == trilinear(4.0, 0.7, 3.0));
}

TEST_CASE("a reused hint gives the same results as a fresh hint", "[table]")
{
    std::vector<double> x, y;
    for (int i = 0; i < 200; ++i) {
        x.push_back(i * 0.5 + 0.001 * i * i);
        y.push_back(std::sin(0.1 * i));
    }
    const Table1D t(x, y);
    const Table3D t3 = make_3d();
    std::mt19937 rng(12345);
    std::uniform_real_distribution<double> wide(-10.0, 150.0);
    std::normal_distribution<double> step(0.0, 0.7);
    std::uniform_real_distribution<double> axis(-3.0, 5.0);
    std::uniform_int_distribution<std::size_t> pick(0, x.size() - 1);

    TableHint kept = 0, kx = 0, ky = 0, kz = 0;
    double q = 10.0;
    for (int n = 0; n < 20000; ++n) {
        // Mix small steps (the common case), far jumps, and exact breakpoints.
        switch (n % 4) {
        case 0: q = wide(rng); break;
        case 1: q = x[pick(rng)]; break;
        default: q += step(rng); break;
        }
        TableHint fresh = 0;
        REQUIRE(t(q, kept) == t(q, fresh));
        REQUIRE(kept < x.size() - 1);

        const double a = axis(rng), b = axis(rng) * 0.2, c = axis(rng);
        TableHint fx = 0, fy = 0, fz = 0;
        REQUIRE(t3(a, b, c, kx, ky, kz) == t3(a, b, c, fx, fy, fz));
    }
}

TEST_CASE("an out-of-range hint is safe and corrected", "[table]")
{
    const Table1D t({0.0, 1.0, 2.0, 3.0}, {0.0, 10.0, 20.0, 30.0});
    TableHint h = 4000000000u;
    CHECK(t(1.5, h) == Approx(15.0));
    CHECK(h == 1);
    h = 4000000000u;
    CHECK(t(0.5, h) == Approx(5.0));
    CHECK(h == 0);
}

TEST_CASE("a NaN query returns NaN without touching the hint", "[table]")
{
    const Table1D t({0.0, 1.0, 2.0}, {0.0, 1.0, 4.0});
    TableHint h = 1;
    CHECK(std::isnan(t(nan_value, h)));
    CHECK(h == 1);
    const Table2D t2 = make_2d();
    TableHint hx = 2, hy = 2;
    CHECK(std::isnan(t2(0.0, nan_value, hx, hy)));
    CHECK(std::isnan(t2(nan_value, 0.0, hx, hy)));
    CHECK((hx == 2 && hy == 2));
    const Table3D t3 = make_3d();
    TableHint a = 0, b = 0, c = 0;
    CHECK(std::isnan(t3(0.0, 0.0, nan_value, a, b, c)));
}

TEST_CASE("non-increasing breakpoints are rejected naming the index and values", "[table]")
{
    CHECK(message_of([] { Table1D({0.0, 0.1, 0.3, 0.2}, {1, 2, 3, 4}); }) ==
          "breakpoint 3 (0.2) is not greater than breakpoint 2 (0.3)");
    CHECK(message_of([] { Table1D({0.0, 1.0, 1.0}, {1, 2, 3}); }) ==
          "breakpoint 2 (1) is not greater than breakpoint 1 (1)");
    CHECK(message_of([] { Table2D({0.0, 1.0}, {5.0, 4.0}, {1, 2, 3, 4}); }) ==
          "y axis: breakpoint 1 (4) is not greater than breakpoint 0 (5)");
    CHECK_THAT(message_of([] { Table3D({0.0}, {0.0}, {1.0, -1.0}, {1, 2}); }),
               Catch::StartsWith("z axis: breakpoint 1 (-1)"));
}

TEST_CASE("non-finite breakpoints and values are rejected naming the index", "[table]")
{
    CHECK(message_of([] { Table1D({0.0, nan_value, 2.0}, {1, 2, 3}); }) ==
          "breakpoint 1 (nan) is not finite");
    CHECK(message_of([] { Table1D({0.0, 1.0, inf_value}, {1, 2, 3}); }) ==
          "breakpoint 2 (inf) is not finite");
    CHECK(message_of([] { Table2D({nan_value}, {0.0}, {1}); }) == "x axis: breakpoint 0 (nan) is not finite");
    CHECK(message_of([] { Table1D({0.0, 1.0}, {1.0, nan_value}); }) == "value 1 (nan) is not finite");
}

TEST_CASE("mismatched and empty table sizes are rejected", "[table]")
{
    CHECK(message_of([] { Table1D({0.0, 1.0, 2.0}, {1.0, 2.0}); }) ==
          "table has 2 values but needs 3 (one per breakpoint)");
    CHECK(message_of([] { Table1D({}, {}); }) == "a table needs at least 1 breakpoint");
    CHECK(message_of([] { Table2D({0.0, 1.0, 2.0}, {0.0, 1.0}, {1, 2, 3, 4, 5}); }) ==
          "table has 5 values but needs 6 (3 x 2 breakpoints)");
    CHECK(message_of([] { Table3D({0.0, 1.0}, {0.0, 1.0}, {0.0, 1.0}, {1, 2, 3}); }) ==
          "table has 3 values but needs 8 (2 x 2 x 2 breakpoints)");
}

TEST_CASE("a ragged 2-D table is rejected naming the short row", "[table]")
{
    CHECK(message_of([] { Table2D::from_rows({0.0, 1.0, 2.0}, {0.0, 1.0}, {{1, 2}, {3, 4}, {5}}); }) ==
          "row 2 has 1 values but there are 2 y breakpoints");
    CHECK(message_of([] { Table2D::from_rows({0.0, 1.0}, {0.0, 1.0}, {{1, 2}}); }) ==
          "table has 1 rows but 2 x breakpoints");
    const Table2D t = Table2D::from_rows({0.0, 1.0}, {0.0, 10.0}, {{1, 2}, {3, 4}});
    TableHint hx = 0, hy = 0;
    CHECK(t(1.0, 0.0, hx, hy) == 3.0);
    CHECK(t(0.5, 5.0, hx, hy) == Approx(2.5));
}
