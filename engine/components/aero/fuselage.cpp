// <fuselage>: whole-body coefficients at one reference point (section 2.5.2), for bodies whose
// asymmetric effects can be neglected (a helicopter fuselage). Like one half of <tail_off> with the
// whole area: the flow at the point is V_O + Ω × r (eq. 2.50), the loads are those of eq. 2.53-2.60.
#include "components/aero/aero_surface.h"
#include "components/aero/aircraft_aerodynamics.h"
#include "components/aero/local_wind.h"

#include <algorithm>

namespace kestrel {
namespace {

class Fuselage final : public Component {
public:
    Fuselage(const XmlNode& node, BuildContext& ctx)
        : Component("fuselage", node.attribute("name").value_or("fuselage"), Loads::aerodynamic)
    {
        area_ = node.child_quantity("area", dim::area);
        if (!(area_ > 0.0))
            node.required_child("area").fail("the reference area must be positive");
        length_ = node.optional_child_quantity("length", dim::length).value_or(0.0);
        if (auto ac = node.child("aero_center"))
            r_ac_ = ac->vector3(dim::length);
        min_airspeed_ = node.optional_child_quantity("min_airspeed", dim::velocity).value_or(0.1);
        if (!(min_airspeed_ > 0.0))
            node.required_child("min_airspeed").fail("<min_airspeed> must be positive: it floors V in p·l/2V");

        std::uint32_t hint = 0;
        coefficients_ = read_coefficient_set(node, ctx, tables_, hint);
        uses_alpha_ = coefficients_.uses(CoefficientVariable::Kind::alpha);
        uses_beta_ = coefficients_.uses(CoefficientVariable::Kind::beta);
        drag_only_ = !coefficients_.present(c_side) && !coefficients_.present(c_lift) && !coefficients_.any_moment();
        if (coefficients_.any_moment() && !(length_ > 0.0))
            node.fail("a moment coefficient (<roll>, <pitch> or <yaw>) needs a positive <length>, the reference "
                      "length of all three moments");
        require_damping_lengths(node, coefficients_, length_, length_, "length", "length");
        coefficients_.hold_constant_terms(ctx, tables_);
        ground_.read(node, ctx, hint);
        compressibility_.read(node);
        wind_.read(node, ctx);

        const std::string prefix = "aero/" + name() + "/";
        loads_.declare(node, ctx, prefix);
        out_alpha_ = ctx.add_output(node, prefix + "alpha", dim::angle, "angle of attack at the reference point");
        out_beta_ = ctx.add_output(node, prefix + "beta", dim::angle, "sideslip angle at the reference point");
        out_airspeed_ = ctx.add_output(node, prefix + "airspeed", dim::velocity, "airspeed at the reference point");
    }

    void fill_cache(const double* signals, TableHint* hints, double* cache) const override
    {
        coefficients_.program.fill_cache(signals, tables_, hints, cache);
    }

    void evaluate(const FlightView& flight, const ComponentIo& io, ForceMoment& out) const override
    {
        const bool need_alpha = uses_alpha_ || io.outputs_wanted, need_beta = uses_beta_ || io.outputs_wanted;
        const Vec3 wind = wind_.present() ? wind_.velocity_bas(io.signals) : Vec3::Zero();
        const LocalFlow flow = drag_only_ && !need_alpha && !need_beta
                                   ? local_speed(flight, r_ac_, wind)
                                   : local_flow(flight, r_ac_, need_alpha, need_beta, wind);
        CoefficientInputs in = coefficient_inputs(flow, io.signals);
        const double rate_scale = length_ / (2.0 * std::max(flow.angles.airspeed, min_airspeed_));
        for (int i = 0; i < 3; ++i)
            in.rate_hat[i] = flight.omg_rel_bas[i] * rate_scale;

        double coef[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
        coefficients_.add_to(in, tables_, io.hints, io.cache, coef);
        double ge_lift = 1.0, ge_drag = 1.0;
        ground_.factors(flight.height_agl, io.hints, ge_lift, ge_drag);
        coef[c_lift] *= ge_lift;
        coef[c_drag] *= ge_drag * compressibility_.drag_factor(flow.mach);

        // Drag alone acts against the local air velocity: T(α, β) of eq. 2.59 applied to [C_D, 0, 0]
        // is −V/|V|, so no angle is needed.
        out = drag_only_ ? drag_loads(flow, r_ac_, area_, coef[c_drag]) : surface_loads(flow, r_ac_, area_, length_, coef);
        if (!io.outputs_wanted)
            return;
        loads_.write(io.signals, out);
        io.signals[out_alpha_] = flow.alpha;
        io.signals[out_beta_] = flow.beta;
        io.signals[out_airspeed_] = flow.angles.airspeed;
    }

private:
    double area_ = 0.0, length_ = 0.0, min_airspeed_ = 0.1;
    bool uses_alpha_ = false, uses_beta_ = false; // by the coefficients
    bool drag_only_ = false;                      // no side force, lift or moment coefficient
    Vec3 r_ac_ = Vec3::Zero();
    CoefficientTables tables_;
    CoefficientSet coefficients_;
    GroundEffect ground_;
    Compressibility compressibility_;
    LocalWind wind_;
    LoadSignals loads_;
    SignalId out_alpha_ = 0, out_beta_ = 0, out_airspeed_ = 0;
};

} // namespace

void register_fuselage(Registry& registry)
{
    registry.add(
        "fuselage",
        [](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
            return std::make_unique<Fuselage>(node, ctx);
        },
        "whole-body coefficients at one reference point, from its local velocity (section 2.5.2)");
}

} // namespace kestrel
