// What the fixed-wing aerodynamic components of section 2.5.1-2.5.3 (<tail_off>, <fuselage>,
// <stabilizer>) share: the six coefficients of one surface, the flow at a point of the body (eq. 2.50),
// the ground-effect and Prandtl–Glauert factors, and the loads of eq. 2.53-2.60.
//
// Conventions (see schemas/tail_off.md): drag, side force and lift act along the aerodynamic axes of
// eq. 2.45-2.47 (x aft along the local air velocity, z up) and are turned into body axes by T(α, β)
// (eq. 2.59). The moment coefficients C_l, C_m, C_n are body-axis moments about the surface's own
// aerodynamic centre, positive right wing down, nose up and nose right, all three normalised by
// q·S·ĉ with one reference length ĉ (eq. 2.56-2.58). They are not turned by T(α) as eq. 2.60 prints
// it: T(α) has x aft and z up and would flip the rolling and yawing moments (errata, moment axes).
#pragma once

#include "components/aero/air_angles.h"
#include "components/aero/coefficient.h"
#include "components/aero/coefficient_program.h"
#include "components/component.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace kestrel {

// Coefficients in the order the loads use them.
enum CoefficientIndex : int { c_drag = 0, c_side = 1, c_lift = 2, c_roll = 3, c_pitch = 4, c_yaw = 5 };
inline constexpr const char* coefficient_element[6] = {"drag", "side", "lift", "roll", "pitch", "yaw"};

struct CoefficientSet {
    Coefficient c[6];
    bool present(int i) const { return !c[i].empty(); }
    bool any_moment() const { return present(c_roll) || present(c_pitch) || present(c_yaw); }
    // True if a present coefficient has a term of that variable (α or β, for the angles to compute).
    bool uses(CoefficientVariable::Kind kind) const
    {
        for (const auto& coefficient : c)
            if (coefficient.uses(kind))
                return true;
        return false;
    }
    // True if any coefficient has a <damping rate="…"> term on that rate axis (0 p, 1 q, 2 r).
    bool damps(int rate_axis) const;
    // The terms of all six, compiled (set by read_coefficient_set), none held until hold_constant_terms.
    CoefficientProgram program;
    // Compiles them again with the terms of step-constant signals held, and reserves their step cache
    // in ctx: it is the component's first, so it reserves no other.
    void hold_constant_terms(BuildContext& ctx, const CoefficientTables& tables);
    // Adds each present coefficient to out[i] (CoefficientProgram::add_to).
    void add_to(const CoefficientInputs& in, const CoefficientTables& tables, TableHint* hints, const double* cache,
                double out[6]) const
    {
        program.add_to(in, tables, hints, cache, out);
    }
};

// Reads those of <drag> <side> <lift> <roll> <pitch> <yaw> under `node` whose bit (1 << index) is in
// `allowed`; a present one that is not allowed fails at itself with `why_not`.
CoefficientSet read_coefficient_set(const XmlNode& node, BuildContext& ctx, CoefficientTables& tables,
                                    std::uint32_t& next_hint, unsigned allowed = 0x3f, const char* why_not = "");

// The air-relative flow at a point r of the body: V_O + Ω × r (eq. 2.50), with the angles of the
// errata for eq. 2.48-2.49, the local dynamic pressure and Mach number. An angle that is neither read by
// the coefficients nor wanted as an output (ComponentIo::outputs_wanted) may be skipped: it is then left 0.
struct LocalFlow {
    Vec3 vel_bas = Vec3::Zero();
    AirAngles angles;
    double alpha = 0.0, beta = 0.0, qbar = 0.0, mach = 0.0;
};
// `wind_bas` is the velocity of the air at the point beyond the aircraft's wind (<local_wind>).
inline LocalFlow local_flow(const FlightView& flight, const Vec3& r_bas, bool need_alpha = true,
                            bool need_beta = true, const Vec3& wind_bas = Vec3::Zero())
{
    LocalFlow f;
    // Eq. 2.50: the air-relative velocity of the point; the air mass does not rotate with the body.
    f.vel_bas = flight.vel_air_bas + flight.omg_rel_bas.cross(r_bas) - wind_bas;
    f.angles = air_angles(f.vel_bas);
    if (need_alpha)
        f.alpha = angle_of_attack(f.angles);
    if (need_beta)
        f.beta = sideslip_angle(f.angles);
    f.qbar = 0.5 * flight.air.density * f.angles.airspeed * f.angles.airspeed;
    f.mach = f.angles.airspeed / flight.air.speed_of_sound;
    return f;
}

// The local velocity, airspeed, dynamic pressure and Mach number of local_flow, without the angles and
// their sines and cosines: all a surface that makes drag alone needs (see drag_loads). The airspeed is
// found as air_angles finds it, so that a surface gives the same loads whether or not its angles are
// wanted as outputs.
inline LocalFlow local_speed(const FlightView& flight, const Vec3& r_bas, const Vec3& wind_bas = Vec3::Zero())
{
    LocalFlow f;
    f.vel_bas = flight.vel_air_bas + flight.omg_rel_bas.cross(r_bas) - wind_bas;
    const double u = f.vel_bas.x(), v = f.vel_bas.y(), w = f.vel_bas.z();
    const double uw = std::sqrt(u * u + w * w);
    f.angles.airspeed = std::sqrt(uw * uw + v * v);
    f.qbar = 0.5 * flight.air.density * f.angles.airspeed * f.angles.airspeed;
    f.mach = f.angles.airspeed / flight.air.speed_of_sound;
    return f;
}

// <ground_effect>: factors on lift and drag as tables of the height of the body reference point above
// the ground (FlightView::height_agl). Without the element, or without one of its tables, a factor is 1.
class GroundEffect {
public:
    void read(const XmlNode& parent, BuildContext& ctx, std::uint32_t& next_hint);
    void factors(double height_agl, TableHint* hints, double& lift, double& drag) const
    {
        // Above the tables' last breakpoints (all of cruise) both are clamped: their end values.
        if (height_agl >= flat_above_) {
            lift = lift_far_;
            drag = drag_far_;
            return;
        }
        lift = lift_ ? (*lift_)(height_agl, hints[hint_]) : 1.0;
        drag = drag_ ? (*drag_)(height_agl, hints[hint_ + 1]) : 1.0;
    }

private:
    std::optional<Table1D> lift_, drag_;
    std::uint32_t hint_ = 0; // lift's hint; drag's is the next
    double flat_above_ = -std::numeric_limits<double>::infinity();
    double lift_far_ = 1.0, drag_far_ = 1.0;
};

// <compressibility max_mach="0.9"/>: drag × 1/√(1 − M²), the Prandtl–Glauert factor, with M clamped
// to max_mach so that the factor stays finite near and above M = 1. Without the element: 1.
class Compressibility {
public:
    void read(const XmlNode& parent);
    double drag_factor(double mach) const
    {
        if (!on_)
            return 1.0;
        const double m = std::min(std::abs(mach), max_mach_);
        return 1.0 / std::sqrt(1.0 - m * m);
    }

private:
    bool on_ = false;
    double max_mach_ = 0.9;
};

// Eq. 2.53-2.55 along the aerodynamic axes, eq. 2.59 into body axes, and the moment of the force's arm
// about O (eq. 2.62): all a surface with no moment coefficients (a stabilizer) makes.
inline ForceMoment arm_loads(const LocalFlow& flow, const Vec3& r_ac_bas, double area, const double coef[6])
{
    ForceMoment fm;
    const double q_s = flow.qbar * area;
    fm.for_bas = aero_to_body(flow.angles, q_s * Vec3(coef[c_drag], coef[c_side], coef[c_lift]));
    fm.mom_bas = r_ac_bas.cross(fm.for_bas);
    return fm;
}

// Eq. 2.53-2.60 for one surface at r_ac_bas: F_b = T(α, β)·q·S·[C_D, C_Y, C_L] and
// M_O = q·S·ĉ·[C_l, C_m, C_n] + r_ac × F_b (moments about the body reference point O).
inline ForceMoment surface_loads(const LocalFlow& flow, const Vec3& r_ac_bas, double area, double length,
                                 const double coef[6])
{
    ForceMoment fm = arm_loads(flow, r_ac_bas, area, coef);
    // Eq. 2.56-2.58 about body axes at the aerodynamic centre, added to the arm of the force (eq. 2.60).
    fm.mom_bas += flow.qbar * area * length * Vec3(coef[c_roll], coef[c_pitch], coef[c_yaw]);
    return fm;
}

// Eq. 2.53 and 2.59 for drag alone: T(α, β)·[D, 0, 0] is −D·V/|V| (at V = 0 the body's x axis, as
// air_angles has it, where the drag is 0 anyway), and the moment about O is its arm alone (eq. 2.62).
inline ForceMoment drag_loads(const LocalFlow& flow, const Vec3& r_ac_bas, double area, double c_drag)
{
    ForceMoment fm;
    const double drag = flow.qbar * area * c_drag;
    const double v = flow.angles.airspeed;
    fm.for_bas = v > 0.0 ? Vec3(flow.vel_bas * (-drag / v)) : Vec3(-drag, 0.0, 0.0);
    fm.mom_bas = r_ac_bas.cross(fm.for_bas);
    return fm;
}

// The inputs of a surface's coefficients at its local flow (rates left for the caller).
inline CoefficientInputs coefficient_inputs(const LocalFlow& flow, const double* signals)
{
    CoefficientInputs in;
    in.signals = signals;
    in.alpha = flow.alpha;
    in.beta = flow.beta;
    in.mach = flow.mach;
    return in;
}

// A wing section lifts with the flow in its own plane (x-z): the cross-flow (independence) principle
// scales lift and pitching moment by cos²β = (u² + w²)/V². At β = 0 nothing changes; in a pure crosswind,
// where α = atan2(w, u) has no meaning, the wing neither lifts nor flips its lift as u changes sign.
inline void apply_section_flow(const LocalFlow& flow, double coef[6])
{
    const double c2 = flow.angles.cos_beta * flow.angles.cos_beta;
    coef[c_lift] *= c2;
    coef[c_pitch] *= c2;
}

// The program's predicate for the signals ctx knows to be constant over a step (at load only).
inline CoefficientProgram::StepConstant step_constant_in(const BuildContext& ctx)
{
    return [&ctx](SignalId id) { return ctx.step_constant(id); };
}

// Rejects <damping> terms whose reference length is missing (length ≤ 0), at the coefficient.
void require_damping_lengths(const XmlNode& node, const CoefficientSet& set, double span, double chord,
                             const char* span_name, const char* chord_name);

// Writes the six standard signals aero/NAME/force-x|y|z and moment-l|m|n (about O).
struct LoadSignals {
    SignalId force[3] = {}, moment[3] = {};
    void declare(const XmlNode& node, BuildContext& ctx, const std::string& prefix);
    void write(double* signals, const ForceMoment& fm) const
    {
        for (int i = 0; i < 3; ++i) {
            signals[force[i]] = fm.for_bas[i];
            signals[moment[i]] = fm.mom_bas[i];
        }
    }
};

} // namespace kestrel
