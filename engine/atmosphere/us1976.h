// US Standard Atmosphere 1976 from -5 km to 86 km geometric height (section 2.4.1).
//
// Follows the 1976 standard rather than the printed equations where they slip (errata.md):
// - the layers are in geopotential height H = r0 h/(r0 + h), r0 = 6 356 766 m (eq. 2.38-2.40);
// - pressure falls with height: p = p_j exp(-g0 M0 (H - H_j)/(R* T_j)) (eq. 2.40);
// - the base pressures are derived at construction from p0 = 101 325 Pa, layer by layer
//   (table 2-1 prints rounded ones, off by up to 1e-4);
// - M0 = 28.9644 kg/kmol, R* = 8314.32 J/(kmol K), g0 = 9.80665 m/s^2 (eq. 2.37 prints 28.9645).
// Temperatures: the layers define the molecular-scale temperature T_M. Above 80 km geometric the
// kinetic temperature T = T_M (M/M0) falls below it (table 8 of the standard, interpolated
// linearly); density (eq. 2.41) and the speed of sound (eq. 2.42) use T_M, the viscosity
// (eq. 2.43) and AirState::temperature use T, as the standard does. Below 80 km T = T_M.
//
// Heights outside [min_geometric_height, max_geometric_height] (or their geopotential equivalents)
// are clamped: the state returned is the one at the nearest end.
//
// Hot/cold days (ISA deviation): temperature_offset dT [K] is added to the temperature at every
// height, T = T_std(H) + dT; the pressure stays the standard pressure at H and the density follows
// from the gas law with the offset temperature, rho = p M0/(R* (T_M + dT)).
#pragma once

#include <array>

namespace kestrel {

struct AirState {
    double temperature;           // kinetic temperature [K]
    double pressure;              // static pressure [Pa]
    double density;               // [kg/m^3]
    double speed_of_sound;        // [m/s]
    double dynamic_viscosity;     // [Pa s]
    double kinematic_viscosity;   // [m^2/s]
};

// The pressure found at one geopotential height, for at_geometric_height_near.
struct AirAnchor {
    double H = 0.0;        // geopotential height, clamped [m']
    double pressure = 0.0; // [Pa]
    int layer = -1;        // -1: none yet
};

class StandardAtmosphere1976 {
public:
    // temperature_offset: sea-level (and every-level) temperature deviation [K]; throws
    // std::invalid_argument when it is non-finite or would make the temperature non-positive.
    explicit StandardAtmosphere1976(double temperature_offset = 0.0);

    AirState at_geometric_height(double h) const;      // h: geometric height [m]
    AirState at_geopotential_height(double H) const;   // H: geopotential height [m']
    // The anchor of at_geometric_height(h), given the pressure it returned there.
    AirAnchor anchor(double h, double pressure) const;
    // The same state at h found from the pressure at an anchor a few tens of metres away in the same
    // layer, without a pow or an exp: p/p_a = (T/T_a)^(−g0 M0/(R* L)) = (1 + x)^n, x = L ΔH/T_a, summed as
    // its binomial series (an exp series in an isothermal layer) while |n x| ≤ 4e-3, where the terms
    // left out are below 1e-23 of the sum. Further away, or in another layer: at_geometric_height(h).
    // The RK4 stages of a step are anchored at its start (a vehicle moves metres within a step).
    AirState at_geometric_height_near(double h, const AirAnchor& anchor) const;

    static constexpr double max_geometric_height = 86000.0;
    static constexpr double min_geometric_height = -5000.0;

    static constexpr double r0 = 6356766.0;            // radius for H = r0 h/(r0 + h) [m]
    static constexpr double g0 = 9.80665;              // [m/s^2]
    static constexpr double R_star = 8314.32;          // universal gas constant [J/(kmol K)]
    static constexpr double M0 = 28.9644;              // sea-level molecular weight [kg/kmol]
    static constexpr double p0 = 101325.0;             // sea-level pressure [Pa]
    static constexpr double T0 = 288.15;               // sea-level temperature [K]
    // ρ0 = p0·M0/(R*·T0) = 1.2250 kg/m³ (eq. 2.41 at sea level).
    static constexpr double sea_level_density = p0 * M0 / (R_star * T0);
    static constexpr double gamma = 1.4;               // ratio of specific heats [-]
    static constexpr double beta_s = 1.458e-6;         // Sutherland constant [kg/(m s K^0.5)]
    static constexpr double sutherland_S = 110.4;      // Sutherland temperature [K]

    static constexpr double geopotential_from_geometric(double h) { return r0 * h / (r0 + h); }
    static constexpr double geometric_from_geopotential(double H) { return r0 * H / (r0 - H); }

private:
    static constexpr int layer_count = 7;
    AirState state_at(double H, int layer, double pressure) const;
    std::array<double, layer_count> base_pressure_{};   // p_j at the base of each layer [Pa]
    double temperature_offset_;
};

} // namespace kestrel
