// Piston engine power (section 2.8.1, eq. 2.214-2.218) as a pure function of throttle, mixture, engine
// speed and the ambient air, with two errata:
// - eq. 2.214 gives a negative absolute manifold pressure at idle (about 600 rpm and above with the
//   throttle closed). Here MAP = clamp(p + (156.9411·δ_t − 158.8034)·RPM, k_idle·p, p): the printed
//   line between an idle floor (a fraction k_idle of the ambient static pressure p) and p itself.
// - eq. 2.215, FAR = 0.1·(2 − δ_m²)·ρ0/ρ, makes the mixture richer as the lever is pulled lean and
//   is at least 0.1·ρ0/ρ, so above about 6000 ft no lever setting reaches a usable fuel-air ratio.
//   Here FAR = FAR0(δ_m)·ρ0/ρ: a table gives the fuel-air ratio the lever meters at sea-level density,
//   and thinner air enriches it (fixed fuel flow, less air), as eq. 2.215 intends.
// Power: P_S = k_s·P_max·MAP·(a·RPM − b) (eq. 2.216, ≥ 0), ΔP = P_max·c·RPM²/RPM_max (eq. 2.217, the
// printed 2700 is the rated speed), P_N = P_S·F_p(FAR) − ΔP (eq. 2.218). c defaults to the printed
// 2.58125e-4 and k_s to 1; when the friction coefficient c is changed, k_s is set so that the rated
// point (sea level, full throttle, RPM_max, F_p = 1) keeps the power the printed constants give it.
// Eq. 2.216 holds the charge's temperature fixed; an optional exponent e multiplies P_S by (T0/T)^e
// (e = 1: the charge density MAP/T sets the power; default 0, as printed).
#pragma once

#include <optional>

#include "math/table.h"
#include "xml/document.h"

namespace kestrel {

struct PistonEngineModel {
    static constexpr double map_throttle_gain = 156.9411; // eq. 2.214 [Pa/rpm]
    static constexpr double map_rpm_drop = 158.8034;      // eq. 2.214 [Pa/rpm]
    static constexpr double static_slope = 7.198759595625e-9;   // a of eq. 2.216 [1/(Pa·rpm)]
    static constexpr double static_offset = 1.84583579375e-6;   // b of eq. 2.216 [1/Pa]
    static constexpr double printed_friction = 2.58125e-4;      // c of eq. 2.217 [1/rpm]
    static constexpr double sea_level_density = 1.225;          // ρ0 of eq. 2.215 [kg/m³]
    static constexpr double sea_level_pressure = 101325.0;      // rated point of the k_s scaling [Pa]
    static constexpr double sea_level_temperature = 288.15;     // T0 [K]

    double max_power = 0.0;      // P_max [W]
    double max_rpm = 2700.0;     // rated speed [rpm]
    double min_rpm = 0.0;        // combustion stops below this speed [rpm]
    double idle_map_ratio = 0.22; // k_idle: MAP floor over ambient static pressure
    double friction = printed_friction;
    double static_scale = 1.0;   // k_s
    double temperature_exponent = 0.0; // e
    double sfc = 0.0;            // specific fuel consumption [kg/J]
    Table1D fuel_air_ratio{{0.0}, {0.0}}; // mixture lever (0..1) → FAR at sea-level density
    Table1D power_factor{{0.0}, {0.0}};   // FAR → F_p
    // Optional <throttle_map>: manifold pressure over ambient as a function of the throttle lever, in
    // place of eq. 2.214's throttle term (which puts nearly all authority between 0.8 and 1). The
    // printed full-throttle drop with rpm is kept. Reads hint 2.
    std::optional<Table1D> throttle_map;

    // Sets k_s from the friction coefficient as the header comment says.
    void calibrate_static_scale();
};

// What the two levers set, which changes only when they move (the engine holds it through a step's
// RK4 stages when both are constant over the step).
struct EngineLevers {
    double throttle = 0.0;      // lever, clamped to 0 (closed) .. 1 (full)
    double map_ratio = 1.0;     // the throttle map's manifold pressure over ambient (1 without a map)
    double sea_level_far = 0.0; // the fuel-air ratio the mixture lever meters at sea-level density
};

struct EngineInputs {
    double rpm = 0.0;      // engine speed [rpm], ≥ 0
    double pressure = 0.0; // ambient static pressure [Pa]
    double density = 0.0;  // ambient density [kg/m³]
    double temperature = PistonEngineModel::sea_level_temperature; // ambient temperature [K]
    bool fuel = true;      // fuel reaches the engine
};

struct EnginePoint {
    double map = 0.0;            // manifold absolute pressure [Pa]
    double fuel_air_ratio = 0.0;
    double power_factor = 0.0;   // F_p
    double static_power = 0.0;   // P_S [W]
    double friction_power = 0.0; // ΔP [W]
    double power = 0.0;          // P_N, net shaft power [W]; negative when the propeller drives the engine
    double fuel_flow = 0.0;      // [kg/s]
};

// The manifold pressure model above (eq. 2.214 kept between the idle floor and p).
double manifold_pressure(double throttle, double rpm, double pressure, double idle_map_ratio);
// The same with a throttle map: clamp(p·ratio(throttle) − (b − a)·RPM, idle·p, p), a and b of eq. 2.214.
double mapped_manifold_pressure(double ratio, double rpm, double pressure, double idle_map_ratio);

// The levers' settings: throttle and mixture clamped to 0 .. 1 and looked up (hints 0 and 2).
EngineLevers engine_levers(const PistonEngineModel& m, double throttle, double mixture, TableHint* hints);

// Eq. 2.214-2.218 at those settings; hint 1, for the power factor. Fuel flow = SFC · max(P_N, 0) while
// it fires.
EnginePoint evaluate_engine(const PistonEngineModel& m, const EngineLevers& levers, const EngineInputs& in,
                            TableHint* hints);

// Reads the engine's own children of <piston_engine> (not its shaft, signals or inertia).
PistonEngineModel read_engine_model(const XmlNode& node);

} // namespace kestrel
