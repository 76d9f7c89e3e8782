#include "components/aero/aerodynamics.h"

#include "components/aero/air_angles.h"
#include "components/aero/coefficient.h"

#include <algorithm>

namespace kestrel {
namespace {

class Aerodynamics final : public Component {
public:
    Aerodynamics(const XmlNode& node, BuildContext& ctx)
        : Component("aerodynamics", node.attribute("name").value_or("aerodynamics"), Loads::aerodynamic)
    {
        wind_axes_ = node.choice_attribute("axes", {"wind", "body"}, "wind") == "wind";
        area_ = node.child_quantity("reference_area", dim::area);
        if (!(area_ > 0.0))
            node.fail("<reference_area> must be positive");
        span_ = node.optional_child_quantity("span", dim::length).value_or(0.0);
        chord_ = node.optional_child_quantity("chord", dim::length).value_or(0.0);
        if (auto p = node.child("reference_point"))
            ref_bas_ = p->vector3(dim::length);
        min_airspeed_ = node.optional_child_quantity("min_airspeed", dim::velocity).value_or(0.1);
        if (!(min_airspeed_ > 0.0))
            node.fail("<min_airspeed> must be positive: it floors V in p·b/2V");

        const char* force_names[3][2] = {{"drag", "x"}, {"side", "y"}, {"lift", "z"}};
        std::uint32_t hint = 0;
        for (int i = 0; i < 3; ++i) {
            const char* used = force_names[i][wind_axes_ ? 0 : 1];
            const char* other = force_names[i][wind_axes_ ? 1 : 0];
            if (auto wrong = node.child(other))
                wrong->fail(std::string("<") + other + "> belongs to axes=\"" + (wind_axes_ ? "body" : "wind") +
                          "\"; this element has axes=\"" + (wind_axes_ ? "wind" : "body") + "\", use <" + used + ">");
            if (auto c = node.child(used))
                force_[i] = read_coefficient(*c, ctx, tables_, hint);
        }
        const char* moment_names[3] = {"roll", "pitch", "yaw"};
        for (int i = 0; i < 3; ++i)
            if (auto c = node.child(moment_names[i])) {
                moment_[i] = read_coefficient(*c, ctx, tables_, hint);
                const double length = i == 1 ? chord_ : span_;
                if (!(length > 0.0))
                    c->fail(std::string("a <") + moment_names[i] + "> coefficient needs a positive <" +
                            (i == 1 ? "chord" : "span") + "> in this <aerodynamics>");
            }
        // p·b/2V and r·b/2V need the span, q·c/2V the chord, wherever a damping term stands.
        for (const auto* c : {&force_[0], &force_[1], &force_[2], &moment_[0], &moment_[1], &moment_[2]})
            for (const auto& t : c->terms)
                if (t.kind == CoefficientTerm::Kind::damping && !((t.rate_axis == 1 ? chord_ : span_) > 0.0))
                    node.fail(std::string("a <damping rate=\"") + "pqr"[t.rate_axis] + "\"> term needs a positive <" +
                              (t.rate_axis == 1 ? "chord" : "span") + "> in this <aerodynamics>");
        for (const auto* c : {&force_[0], &force_[1], &force_[2], &moment_[0], &moment_[1], &moment_[2]}) {
            need_alpha_ = need_alpha_ || c->uses(CoefficientVariable::Kind::alpha);
            need_beta_ = need_beta_ || c->uses(CoefficientVariable::Kind::beta);
            for (const auto& t : c->terms)
                need_rates_ = need_rates_ || t.kind == CoefficientTerm::Kind::damping;
        }
        for (int i = 0; i < 3; ++i)
            has_moment_ = has_moment_ || !moment_[i].empty();
        drag_only_ = wind_axes_ && force_[1].empty() && force_[2].empty();
        at_origin_ = ref_bas_.isZero(0.0);
        const std::string prefix = "aero/" + name() + "/";
        for (int i = 0; i < 3; ++i) {
            out_force_[i] = ctx.add_output(node, prefix + "force-" + "xyz"[i], dim::force,
                                           "this component's force, body axes");
            out_moment_[i] = ctx.add_output(node, prefix + "moment-" + "lmn"[i], dim::moment,
                                            "this component's moment about the body reference point, body axes");
        }
    }

    void evaluate(const FlightView& flight, const ComponentIo& io, ForceMoment& out) const override
    {
        // Drag alone, of neither α nor β (a NASA sphere or brick): it acts against the air velocity, and
        // T(α, β) of eq. 2.59 reduces to −V/|V|, so no angle is found.
        const bool drag_only = drag_only_ && !need_alpha_ && !need_beta_;
        const AirAngles angles = drag_only ? AirAngles{flight.airspeed} : air_angles(flight.vel_air_bas);
        const double qbar = flight.dynamic_pressure;
        CoefficientInputs in;
        in.signals = io.signals;
        in.mach = flight.mach;
        if (need_alpha_)
            in.alpha = angle_of_attack(angles);
        if (need_beta_)
            in.beta = sideslip_angle(angles);
        if (need_rates_) {
            const double two_v = 2.0 * std::max(angles.airspeed, min_airspeed_);
            in.rate_hat[0] = flight.omg_rel_bas.x() * span_ / two_v;
            in.rate_hat[1] = flight.omg_rel_bas.y() * chord_ / two_v;
            in.rate_hat[2] = flight.omg_rel_bas.z() * span_ / two_v;
        }

        Vec3 for_bas;
        if (drag_only) {
            const double drag = qbar * area_ * (force_[0].empty() ? 0.0 : force_[0].evaluate(in, tables_, io.hints));
            // At V = 0 the aerodynamic x axis is the body's (air_angles' convention), and the drag is 0.
            for_bas = angles.airspeed > 0.0 ? Vec3(flight.vel_air_bas * (-drag / angles.airspeed))
                                            : Vec3(-drag, 0.0, 0.0);
        } else {
            Vec3 c_force;
            for (int i = 0; i < 3; ++i)
                c_force[i] = force_[i].empty() ? 0.0 : force_[i].evaluate(in, tables_, io.hints);
            const Vec3 for_coef = qbar * area_ * c_force;
            // Eq. 2.59: drag, side force and lift act along the aerodynamic axes.
            for_bas = wind_axes_ ? aero_to_body(angles, for_coef) : for_coef;
        }

        // Eq. 2.60: the force acting at the reference point adds its arm about the body origin.
        Vec3 mom_bas = at_origin_ ? Vec3::Zero() : Vec3(ref_bas_.cross(for_bas));
        if (has_moment_) {
            const double lengths[3] = {span_, chord_, span_};
            for (int i = 0; i < 3; ++i)
                mom_bas[i] += moment_[i].empty() ? 0.0 : qbar * area_ * lengths[i] * moment_[i].evaluate(in, tables_, io.hints);
        }

        out.for_bas = for_bas;
        out.mom_bas = mom_bas;
        if (!io.outputs_wanted)
            return;
        for (int i = 0; i < 3; ++i) {
            io.signals[out_force_[i]] = for_bas[i];
            io.signals[out_moment_[i]] = mom_bas[i];
        }
    }

private:
    bool wind_axes_ = true;
    double area_ = 0.0, span_ = 0.0, chord_ = 0.0, min_airspeed_ = 0.1;
    Vec3 ref_bas_ = Vec3::Zero();
    bool need_alpha_ = false, need_beta_ = false, need_rates_ = false, has_moment_ = false, drag_only_ = false;
    bool at_origin_ = true; // the reference point is O: the force has no arm
    CoefficientTables tables_;
    Coefficient force_[3];
    Coefficient moment_[3];
    SignalId out_force_[3] = {}, out_moment_[3] = {};
};

} // namespace

void register_aerodynamics(Registry& registry)
{
    registry.add(
        "aerodynamics",
        [](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
            return std::make_unique<Aerodynamics>(node, ctx);
        },
        "whole-body aerodynamic coefficients: drag/side/lift or C_X/C_Y/C_Z, C_l/C_m/C_n, tables and damping");
}

} // namespace kestrel
