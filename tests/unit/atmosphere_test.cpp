// US Standard Atmosphere 1976 (section 2.4.1) against the public reference table and the errata.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "atmosphere/us1976.h"
#include "reference_data.h"

using namespace kestrel;

namespace {

constexpr double ft = 0.3048;   // exactly

struct ReferenceRow {
    double H, Z, T, p, rho, a, mu;
};

// Reads the leading numeric columns of us1976.csv (H, Z, T, TM, p, rho, a, mu); the documentary
// columns after them are ignored.
std::vector<ReferenceRow> read_us1976(const std::filesystem::path& path)
{
    std::ifstream in(path);
    REQUIRE(in.good());
    std::string line;
    std::getline(in, line);
    REQUIRE(line.rfind("H_geopotential_m,Z_geometric_m,T_K,TM_K,p_Pa,rho_kg_m3,a_m_s,mu_Pa_s", 0) == 0);
    std::vector<ReferenceRow> rows;
    while (std::getline(in, line)) {
        if (line.empty())
            continue;
        std::istringstream s(line);
        std::string field;
        double v[8];
        for (double& x : v) {
            REQUIRE(std::getline(s, field, ','));
            x = std::stod(field);
        }
        rows.push_back({v[0], v[1], v[2], v[4], v[5], v[6], v[7]});
    }
    REQUIRE(rows.size() >= 10);
    return rows;
}

double rel(double value, double reference) { return std::abs(value / reference - 1.0); }

// Worst relative error per column over the table, for the state function `at`.
template <class F>
void check_against_table(const std::vector<ReferenceRow>& rows, F&& at)
{
    double worst[5] = {};
    for (const ReferenceRow& row : rows) {
        const AirState s = at(row);
        const double e[5] = {rel(s.temperature, row.T), rel(s.pressure, row.p), rel(s.density, row.rho),
                             rel(s.speed_of_sound, row.a), rel(s.dynamic_viscosity, row.mu)};
        INFO("H = " << row.H << " m'");
        CHECK(e[0] < 1e-5);
        CHECK(e[1] < 1e-5);
        CHECK(e[2] < 1e-5);
        CHECK(e[3] < 1e-5);
        CHECK(e[4] < 1e-5);
        CHECK(s.kinematic_viscosity == Approx(s.dynamic_viscosity / s.density).epsilon(1e-15));
        for (int i = 0; i < 5; ++i)
            worst[i] = std::max(worst[i], e[i]);
    }
    INFO("worst relative error T " << worst[0] << ", p " << worst[1] << ", rho " << worst[2] << ", a "
                                   << worst[3] << ", mu " << worst[4]);
    CHECK(*std::max_element(worst, worst + 5) < 1e-5);
}

} // namespace

TEST_CASE("US 1976 atmosphere matches the reference table at every geopotential height to 1e-5", "[atmosphere]")
{
    const auto path = kestrel::test::reference_file("us1976.csv");
    if (!path)
        return;
    const StandardAtmosphere1976 atm;
    check_against_table(read_us1976(*path), [&](const ReferenceRow& r) { return atm.at_geopotential_height(r.H); });
}

TEST_CASE("US 1976 atmosphere matches the reference table at the geometric heights to 1e-5", "[atmosphere]")
{
    const auto path = kestrel::test::reference_file("us1976.csv");
    if (!path)
        return;
    const StandardAtmosphere1976 atm;
    const auto rows = read_us1976(*path);
    for (const ReferenceRow& r : rows)   // the table's own H(Z), to its millimetre rounding of Z
        CHECK(StandardAtmosphere1976::geopotential_from_geometric(r.Z) == Approx(r.H).margin(1e-3));
    check_against_table(rows, [&](const ReferenceRow& r) { return atm.at_geometric_height(r.Z); });
}

TEST_CASE("pressure and density fall with height through every layer (erratum of eq. 2.40)", "[atmosphere]")
{
    const StandardAtmosphere1976 atm;
    AirState below = atm.at_geometric_height(StandardAtmosphere1976::min_geometric_height);
    for (double h = StandardAtmosphere1976::min_geometric_height + 50.0;
         h <= StandardAtmosphere1976::max_geometric_height; h += 50.0) {
        const AirState s = atm.at_geometric_height(h);
        INFO("h = " << h << " m");
        REQUIRE(s.pressure < below.pressure);
        REQUIRE(s.density < below.density);
        below = s;
    }
    // In the isothermal layers (the exponential branch) the drop has the hydrostatic scale height.
    for (double H : {15000.0, 49000.0}) {
        const double T = atm.at_geopotential_height(H).temperature;
        const double scale = StandardAtmosphere1976::R_star * T
                           / (StandardAtmosphere1976::g0 * StandardAtmosphere1976::M0);
        const double ratio = atm.at_geopotential_height(H + 1000.0).pressure / atm.at_geopotential_height(H).pressure;
        CHECK(ratio == Approx(std::exp(-1000.0 / scale)).epsilon(1e-12));
    }
}

TEST_CASE("temperature and pressure are continuous across every layer boundary", "[atmosphere]")
{
    const StandardAtmosphere1976 atm;
    for (double Hb : {11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0}) {
        const AirState lo = atm.at_geopotential_height(std::nextafter(Hb, 0.0));
        const AirState hi = atm.at_geopotential_height(Hb);
        INFO("boundary H = " << Hb << " m'");
        CHECK(hi.temperature == Approx(lo.temperature).epsilon(1e-12));
        CHECK(hi.pressure == Approx(lo.pressure).epsilon(1e-12));
    }
}

TEST_CASE("above 80 km the kinetic temperature falls below the molecular-scale one (US 1976 table 8)", "[atmosphere]")
{
    const StandardAtmosphere1976 atm;
    const auto molecular_scale_T = [](const AirState& s) {
        return s.speed_of_sound * s.speed_of_sound * StandardAtmosphere1976::M0
             / (StandardAtmosphere1976::gamma * StandardAtmosphere1976::R_star);
    };
    const AirState low = atm.at_geopotential_height(78000.0);
    CHECK(low.temperature == Approx(molecular_scale_T(low)).epsilon(1e-14));
    const AirState top = atm.at_geopotential_height(84852.0);
    CHECK(molecular_scale_T(top) == Approx(186.946).epsilon(1e-6));
    CHECK(top.temperature == Approx(186.946 * 0.999579).epsilon(1e-6));   // M/M0 at 86 km
    // The density follows T_M, not T: rho = p M0/(R* T_M) (eq. 2.41).
    CHECK(top.density == Approx(top.pressure * StandardAtmosphere1976::M0
                                / (StandardAtmosphere1976::R_star * molecular_scale_T(top))).epsilon(1e-12));
}

TEST_CASE("geopotential conversion matters: treating h as H errs by more than 1e-3 at 30000 ft", "[atmosphere]")
{
    const StandardAtmosphere1976 atm;
    const double h = 30000.0 * ft;
    const AirState right = atm.at_geometric_height(h);
    const AirState wrong = atm.at_geopotential_height(h);   // the slip of eq. 2.38-2.40
    CHECK(rel(wrong.pressure, right.pressure) > 1e-3);
    CHECK(rel(wrong.density, right.density) > 1e-3);
    CHECK(right.pressure > wrong.pressure);   // H < h: the true state is lower down
    CHECK(StandardAtmosphere1976::geopotential_from_geometric(h) == Approx(h * 6356766.0 / (6356766.0 + h)));
    CHECK(StandardAtmosphere1976::geometric_from_geopotential(StandardAtmosphere1976::geopotential_from_geometric(h))
          == Approx(h).epsilon(1e-15));
}

TEST_CASE("sea level is 288.15 K, 101325 Pa, 1.225 kg/m3, 340.294 m/s", "[atmosphere]")
{
    const AirState s = StandardAtmosphere1976().at_geometric_height(0.0);
    CHECK(s.temperature == 288.15);
    CHECK(s.pressure == 101325.0);
    CHECK(s.density == Approx(1.225).epsilon(1e-5));
    CHECK(s.speed_of_sound == Approx(340.294).epsilon(1e-6));
    CHECK(s.dynamic_viscosity == Approx(1.7894e-5).epsilon(1e-4));
    CHECK(s.kinematic_viscosity == Approx(1.4607e-5).epsilon(1e-4));
}

TEST_CASE("a temperature offset raises T by the offset, keeps the pressure and lowers the density by the gas law", "[atmosphere]")
{
    const StandardAtmosphere1976 standard;
    for (double offset : {15.0, -20.0}) {
        const StandardAtmosphere1976 day(offset);
        for (double h : {-2000.0, 0.0, 9144.0, 25000.0, 60000.0, 85000.0}) {
            const AirState s0 = standard.at_geometric_height(h);
            const AirState s = day.at_geometric_height(h);
            INFO("offset " << offset << " K, h " << h << " m");
            CHECK(s.temperature == Approx(s0.temperature + offset).epsilon(1e-14));
            CHECK(s.pressure == s0.pressure);
            // Gas law at the same pressure: rho T is kept (below 80 km, where T is T_M).
            if (h < 80000.0)
                CHECK(s.density * s.temperature == Approx(s0.density * s0.temperature).epsilon(1e-14));
            CHECK((s.density < s0.density) == (offset > 0.0));
            CHECK((s.speed_of_sound > s0.speed_of_sound) == (offset > 0.0));
        }
    }
    CHECK_THROWS_AS(StandardAtmosphere1976(-300.0), std::invalid_argument);
    CHECK_THROWS_AS(StandardAtmosphere1976(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TEST_CASE("heights outside -5 km to 86 km clamp to the end states", "[atmosphere]")
{
    const StandardAtmosphere1976 atm;
    const AirState top = atm.at_geometric_height(StandardAtmosphere1976::max_geometric_height);
    const AirState bottom = atm.at_geometric_height(StandardAtmosphere1976::min_geometric_height);
    CHECK(atm.at_geometric_height(1.0e6).pressure == top.pressure);
    CHECK(atm.at_geometric_height(86000.001).density == top.density);
    CHECK(atm.at_geopotential_height(1.0e5).temperature == top.temperature);
    CHECK(atm.at_geometric_height(-1.0e4).pressure == bottom.pressure);
    CHECK(atm.at_geopotential_height(-1.0e4).density == bottom.density);
    CHECK(bottom.temperature == Approx(288.15 + 6.5e-3 * 5003.9).epsilon(1e-5));   // H(-5 km) = -5003.9 m'
    CHECK(std::isfinite(atm.at_geometric_height(std::numeric_limits<double>::max()).pressure));
    CHECK(top.pressure > 0.0);
}

TEST_CASE("the air found from a nearby anchor is the air found from scratch, to a few ulp, in every layer",
          "[atmosphere]")
{
    for (const double offset : {0.0, 15.0, -20.0}) {
        const StandardAtmosphere1976 atm(offset);
        double worst = 0.0;
        int anchored = 0;
        // Anchors through every layer (and below sea level), queries up to ±30 m away.
        for (double h0 = -4900.0; h0 < 85900.0; h0 += 733.1) {
            const AirAnchor anchor = atm.anchor(h0, atm.at_geometric_height(h0).pressure);
            for (const double dh : {-30.0, -7.3, -0.01, 0.0, 0.02, 3.9, 12.5, 30.0}) {
                const AirState near = atm.at_geometric_height_near(h0 + dh, anchor);
                const AirState far = atm.at_geometric_height(h0 + dh);
                worst = std::max(worst, std::abs(near.pressure - far.pressure) / far.pressure);
                CHECK(near.temperature == far.temperature);
                CHECK(near.speed_of_sound == far.speed_of_sound);
                CHECK(near.density == Approx(far.density).epsilon(1e-14));
                CHECK(near.kinematic_viscosity == Approx(far.kinematic_viscosity).epsilon(1e-14));
                anchored += near.pressure != far.pressure ? 1 : 0;
            }
        }
        INFO("temperature offset " << offset << " K: worst pressure difference " << worst);
        // The pow of eq. 2.39 carries the rounding of T_b/T times its exponent, up to 34 (20-32 km): the
        // two agree to that. The series, of terms in ΔH, does not amplify it.
        CHECK(worst < 40 * std::numeric_limits<double>::epsilon());
        CHECK(anchored > 0); // the series did the work, or the test would prove nothing
    }
}

TEST_CASE("far from its anchor, or across a layer boundary, the air is found from scratch", "[atmosphere]")
{
    const StandardAtmosphere1976 atm;
    const double h0 = 10990.0; // 10 m below the tropopause (geometric 11 019 m is H = 11 000 m')
    const AirAnchor anchor = atm.anchor(h0, atm.at_geometric_height(h0).pressure);
    for (const double h : {h0 + 40.0, h0 - 200.0, h0 + 1000.0, 90000.0, -6000.0}) {
        INFO("h = " << h);
        CHECK(atm.at_geometric_height_near(h, anchor).pressure == atm.at_geometric_height(h).pressure);
    }
    // No anchor yet: from scratch.
    CHECK(atm.at_geometric_height_near(500.0, AirAnchor{}).pressure == atm.at_geometric_height(500.0).pressure);
}
