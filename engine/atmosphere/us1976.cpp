#include "atmosphere/us1976.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace kestrel {

namespace {

using Atm = StandardAtmosphere1976;

// Table 2-1 (US 1976 table 4): base geopotential height [m'], lapse rate dT_M/dH [K/m'],
// base molecular-scale temperature [K]. Base pressures are derived, not copied (errata).
struct Layer {
    double H;
    double lapse;
    double T;
};
constexpr std::array<Layer, 7> layers{{
    {0.0, -6.5e-3, 288.15},
    {11000.0, 0.0, 216.65},
    {20000.0, 1.0e-3, 216.65},
    {32000.0, 2.8e-3, 228.65},
    {47000.0, 0.0, 270.65},
    {51000.0, -2.8e-3, 270.65},
    {71000.0, -2.0e-3, 214.65},
}};

constexpr double g0_M0_over_R = Atm::g0 * Atm::M0 / Atm::R_star;   // [K/m']

// Molecular-weight ratio M/M0 from 80 km to 86 km geometric every 0.5 km (US 1976 table 8).
constexpr double mw_ratio_z0 = 80000.0;
constexpr double mw_ratio_dz = 500.0;
constexpr std::array<double, 13> mw_ratio{{1.000000, 0.999996, 0.999989, 0.999971, 0.999941,
                                           0.999909, 0.999870, 0.999829, 0.999786, 0.999741,
                                           0.999694, 0.999641, 0.999579}};

// The coefficients of the series at_geometric_height_near sums, per layer: for (1 + x)^n the binomial
// coefficients a_k = n(n − 1)…(n − k + 1)/k!, for e^x a_k = 1/k! (k = 1 … 7), each the last times
// (n − k + 1)/k or 1/k.
constexpr auto series_coefficients = [] {
    std::array<std::array<double, 7>, layers.size()> a{};
    for (std::size_t j = 0; j < layers.size(); ++j) {
        const double n = layers[j].lapse == 0.0 ? 0.0 : -g0_M0_over_R / layers[j].lapse;
        double term = 1.0;
        for (std::size_t k = 1; k <= 7; ++k) {
            const double kd = static_cast<double>(k);
            term *= layers[j].lapse == 0.0 ? 1.0 / kd : (n - (kd - 1.0)) / kd;
            a[j][k - 1] = term;
        }
    }
    return a;
}();

constexpr double H_min = Atm::geopotential_from_geometric(Atm::min_geometric_height);
constexpr double H_max = Atm::geopotential_from_geometric(Atm::max_geometric_height);
constexpr double H_mw_start = Atm::geopotential_from_geometric(mw_ratio_z0);

// The geopotential height of geometric h, both clamped to the table's range.
double clamped_geopotential(double h)
{
    return std::clamp(Atm::geopotential_from_geometric(std::clamp(h, Atm::min_geometric_height,
                                                                  Atm::max_geometric_height)),
                      H_min, H_max);
}

// Index of the layer holding H; layers[0] extends below 0 and the last above 84.852 km. Searched
// from the ground up: aircraft fly in the first layer or two.
int layer_index(double H)
{
    int j = 0;
    while (j + 1 < static_cast<int>(layers.size()) && H >= layers[static_cast<std::size_t>(j + 1)].H)
        ++j;
    return j;
}

// Pressure at H from the base of layer j (eq. 2.39, and eq. 2.40 with the errata sign).
double layer_pressure(const Layer& L, double p_base, double H)
{
    const double dH = H - L.H;
    if (L.lapse == 0.0)
        return p_base * std::exp(-g0_M0_over_R * dH / L.T);
    const double T = L.T + L.lapse * dH;
    return p_base * std::pow(L.T / T, g0_M0_over_R / L.lapse);
}

// M/M0 at geopotential H (1 below 80 km geometric), linear in geometric height as in table 8.
double molecular_weight_ratio(double H)
{
    if (H <= H_mw_start)
        return 1.0;
    const double s = (Atm::geometric_from_geopotential(H) - mw_ratio_z0) / mw_ratio_dz;
    const double i_max = static_cast<double>(mw_ratio.size() - 1);
    const double sc = std::clamp(s, 0.0, i_max);
    const auto i = std::min(static_cast<std::size_t>(sc), mw_ratio.size() - 2);
    const double t = sc - static_cast<double>(i);
    return mw_ratio[i] + t * (mw_ratio[i + 1] - mw_ratio[i]);
}

} // namespace

StandardAtmosphere1976::StandardAtmosphere1976(double temperature_offset)
    : temperature_offset_(temperature_offset)
{
    static_assert(layers.size() == layer_count, "one base pressure per layer of table 2-1");
    base_pressure_[0] = p0;
    for (std::size_t j = 1; j < layers.size(); ++j)
        base_pressure_[j] = layer_pressure(layers[j - 1], base_pressure_[j - 1], layers[j].H);

    // The coldest standard temperature is at the top (T ~ 186.87 K).
    const double T_top = layers.back().T + layers.back().lapse * (H_max - layers.back().H);
    const double T_min_kinetic = T_top * molecular_weight_ratio(H_max);
    if (!std::isfinite(temperature_offset) || T_min_kinetic + temperature_offset <= 0.0)
        throw std::invalid_argument("US 1976 atmosphere: temperature offset must be finite and above "
                                    + std::to_string(-T_min_kinetic) + " K, got "
                                    + std::to_string(temperature_offset));
}

AirState StandardAtmosphere1976::at_geometric_height(double h) const
{
    return at_geopotential_height(clamped_geopotential(h));
}

AirState StandardAtmosphere1976::at_geopotential_height(double H) const
{
    H = std::clamp(H, H_min, H_max);
    const int j = layer_index(H);
    const auto ju = static_cast<std::size_t>(j);
    return state_at(H, j, layer_pressure(layers[ju], base_pressure_[ju], H));
}

AirAnchor StandardAtmosphere1976::anchor(double h, double pressure) const
{
    const double H = clamped_geopotential(h);
    return {H, pressure, layer_index(H)};
}

AirState StandardAtmosphere1976::at_geometric_height_near(double h, const AirAnchor& anchor) const
{
    const double H = clamped_geopotential(h);
    if (anchor.layer < 0)
        return at_geopotential_height(H);
    const auto j = static_cast<std::size_t>(anchor.layer);
    const Layer& L = layers[j];
    // The layers as layer_index has them: the first extends down, the last up.
    const bool same_layer = (j == 0 || H >= L.H) && (j + 1 == layers.size() || H < layers[j + 1].H);
    const double dH = H - anchor.H;
    // |n x| = g0 M0 |ΔH|/(R* T_a) <= 4e-3, with T_a >= 180 K at every height.
    if (!same_layer || std::abs(g0_M0_over_R * dH) > 4e-3 * 180.0)
        return at_geopotential_height(H);
    // Eq. 2.39: p/p_a = (1 + x)^n, x = L ΔH/T_a, n = −g0 M0/(R* L); eq. 2.40 (isothermal): p/p_a = e^x,
    // x = −g0 M0 ΔH/(R* T). Either way 1 + a_1 x + … + a_7 x⁷, the a_k of series_coefficients, by Horner.
    const double x = L.lapse == 0.0 ? -g0_M0_over_R * dH / L.T : L.lapse * dH / (L.T + L.lapse * (anchor.H - L.H));
    const auto& a = series_coefficients[j];
    double sum = a[6];
    for (std::size_t k = a.size() - 1; k-- > 0;)
        sum = a[k] + x * sum;
    const double ratio = 1.0 + x * sum;
    return state_at(H, anchor.layer, anchor.pressure * ratio);
}

AirState StandardAtmosphere1976::state_at(double H, int j, double p) const
{
    const Layer& L = layers[static_cast<std::size_t>(j)];
    const double TM_std = L.T + L.lapse * (H - L.H);   // (eq. 2.38)
    const double TM = TM_std + temperature_offset_;
    const double T = TM_std * molecular_weight_ratio(H) + temperature_offset_;

    AirState s;
    s.temperature = T;
    s.pressure = p;
    s.density = p * M0 / (R_star * TM);                               // (eq. 2.41)
    s.speed_of_sound = std::sqrt(gamma * R_star * TM / M0);           // (eq. 2.42)
    s.dynamic_viscosity = beta_s * T * std::sqrt(T) / (T + sutherland_S);   // (eq. 2.43)
    s.kinematic_viscosity = s.dynamic_viscosity / s.density;          // (eq. 2.44)
    return s;
}

} // namespace kestrel
