// A fixed-pitch propeller (section 2.8.2): T = ρ·n²·D⁴·C_T (eq. 2.219), P = ρ·n³·D⁵·C_P (eq. 2.220),
// J = V/(n·D) (eq. 2.221), Q = P/(2π·n) = ρ·n²·D⁵·C_P/(2π) (eq. 2.222). C_T and C_P are tables of J,
// or of J and the blade pitch angle (at 0.75 R) for a 2-D table, clamped at their ends. The thrust and
// torque are written with n² so they stay finite and vanish as n → 0; only J divides by n, which is
// floored at min_rps there.
#pragma once

#include "math/rotation.h"
#include "math/table.h"
#include "xml/document.h"

#include <variant>

namespace kestrel {

// C_T or C_P: a table of J (1-D) or of J and pitch (2-D), times a factor. Two hints.
struct PropellerCoefficient {
    std::variant<Table1D, Table2D> table{Table1D({0.0}, {0.0})};
    double factor = 1.0;

    double operator()(double j, double pitch, TableHint* hints) const
    {
        if (const auto* t1 = std::get_if<Table1D>(&table))
            return factor * (*t1)(j, hints[0]);
        return factor * std::get<Table2D>(table)(j, pitch, hints[0], hints[1]);
    }
};

struct PropellerModel {
    static constexpr double min_rps = 0.1; // floor on n in J = V/(n·D) [rev/s]

    double diameter = 0.0;                // D [m]
    Vec3 position_bas = Vec3::Zero();     // hub, from the body reference point [m]
    Vec3 axis_bas = Vec3::UnitX();        // unit thrust direction
    double spin_sign = 1.0;               // +1: spins right-handed about axis_bas (clockwise seen from behind)
    double inertia = 0.0;                 // polar moment of inertia [kg·m²]
    double pitch = 0.0;                   // blade angle at 0.75 R [rad], for 2-D tables
    PropellerCoefficient thrust_coefficient, power_coefficient;
    bool shared_advance_axis = false;     // both tables of J alone, on the same breakpoints
};

struct PropellerPoint {
    double advance_ratio = 0.0; // J
    double ct = 0.0, cp = 0.0;
    double thrust = 0.0;        // along axis_bas [N]; negative when windmilling
    double torque = 0.0;        // the air's torque against the rotation [N·m]
    double power = 0.0;         // absorbed from the shaft [W]
    double efficiency = 0.0;    // η = J·C_T/C_P while both are positive, else 0
};

// n: propeller speed [rev/s] (≥ 0); v_axial: air speed through the disc along axis_bas [m/s]. Four hints.
PropellerPoint evaluate_propeller(const PropellerModel& m, double density, double n, double v_axial,
                                  TableHint* hints);

// Reads a <propeller> element.
PropellerModel read_propeller(const XmlNode& node);

} // namespace kestrel
