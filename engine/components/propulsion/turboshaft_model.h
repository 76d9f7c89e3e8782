// A turboshaft engine's power (schemas/turboshaft.md) as pure functions of its fuel control's demand and
// the ambient air. The model document has no turbine engine (section 2.8 is the piston engine and the
// propeller); this is the simplest model a rotor-speed governor can act on:
// - power available: P_av = P_rated·(p/p0)·(T0/T)^n, the rated power at sea level on a standard day
//   lapsed with the inlet's pressure and temperature (the US 1976 air, eq. 2.38-2.40). The exponent n
//   (default 0.5) is engineering judgement, not T700 data;
// - commanded power: P_cmd = demand·P_av, demand in [0, 1] (0 while the engine has failed);
// - delivered power P, a continuous state lagging the command: dP/dt = (P_cmd − P)/τ, integrated by RK4
//   with the rigid body (eq. 2.32-2.36). Steady, dP/dt = 0 exactly at P = P_cmd.
#pragma once

#include "xml/document.h"

namespace kestrel {

struct TurboshaftModel {
    static constexpr double sea_level_pressure = 101325.0;  // p0 [Pa]
    static constexpr double sea_level_temperature = 288.15; // T0 [K]

    double rated_power = 0.0;          // P_rated [W], sea level, standard day
    double temperature_exponent = 0.5; // n
    double time_constant = 0.5;        // τ [s]
    double sfc = 0.0;                  // specific fuel consumption [kg/J]
};

// P_av at static pressure `pressure` [Pa] and temperature `temperature` [K].
double power_available(const TurboshaftModel& m, double pressure, double temperature);

// dP/dt of the delivered power `power` towards `commanded`.
inline double power_rate(const TurboshaftModel& m, double commanded, double power)
{
    return (commanded - power) / m.time_constant;
}

// Reads the engine's own children of <turboshaft>: <rated_power>, <temperature_exponent>,
// <time_constant>, <specific_fuel_consumption> (not its shaft, signals, inertia or gear).
TurboshaftModel read_turboshaft_model(const XmlNode& node);

} // namespace kestrel
