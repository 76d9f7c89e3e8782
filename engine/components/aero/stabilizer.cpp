// <stabilizer type="horizontal|vertical">: a tail surface at its aerodynamic centre (section 2.5.3).
// It sees the local air velocity V_O + Ω × r_AC (eq. 2.50), which gives pitch and yaw damping from the
// tail arm. The horizontal one makes drag and lift at α_h = α_local + i_h − (∂ε/∂α)·α (eq. 2.61 with
// the erratum's minus: downwash lowers the tail's angle of attack), the vertical one drag and side
// force at its local sideslip. Moments come only from the force's arm, M = r_AC × F (eq. 2.62).
// A horizontal one's incidence may follow a signal (a stabilator): i_h = fixed value + signal, read at
// every evaluation.
#include "components/aero/aero_surface.h"
#include "components/aero/aircraft_aerodynamics.h"
#include "components/aero/local_wind.h"
#include "xml/units.h"

#include <cmath>
#include <numbers>

namespace kestrel {
namespace {

class Stabilizer final : public Component {
public:
    Stabilizer(const XmlNode& node, BuildContext& ctx)
        : Component("stabilizer", node.attribute("name").value_or("stabilizer"), Loads::aerodynamic)
    {
        horizontal_ = node.choice_attribute("type", {"horizontal", "vertical"}, nullptr) == "horizontal";
        area_ = node.child_quantity("area", dim::area);
        if (!(area_ > 0.0))
            node.required_child("area").fail("the stabilizer area must be positive");
        r_ac_ = node.required_child("aero_center").vector3(dim::length);

        for (const char* only_horizontal : {"incidence", "downwash_gradient"})
            if (!horizontal_)
                if (auto wrong = node.child(only_horizontal))
                    wrong->fail(std::string("<") + only_horizontal + "> belongs to a type=\"horizontal\" stabilizer");
        if (horizontal_) {
            if (auto i = node.child("incidence")) {
                // <incidence signal="NAME"/> makes i_h follow a signal (a stabilator); a value, when
                // given too, is added to it. Without the attribute the element is a value, as before.
                if (const auto signal = i->attribute("signal")) {
                    incidence_signal_ = ctx.read_signal(*i, *signal);
                    const Dimension d = ctx.info(incidence_signal_).dim;
                    if (!(d == dim::angle))
                        i->fail("incidence signal '" + *signal + "' must be an angle (i_h, trailing edge down "
                                "positive); it is " + describe(d));
                    has_incidence_signal_ = true;
                    if (!i->text().empty())
                        incidence_ = i->quantity(dim::angle);
                    else if (i->attribute("unit"))
                        i->fail("a unit but no value: give the fixed part of i_h as the text, or leave out "
                                "the unit (the signal is already an angle)");
                } else {
                    incidence_ = i->quantity(dim::angle);
                }
            }
            downwash_gradient_ = node.optional_child_quantity("downwash_gradient", dim::none).value_or(0.0);
        }

        std::uint32_t hint = 0;
        const int lifting = horizontal_ ? c_lift : c_side;
        const unsigned allowed = (1u << c_drag) | (1u << lifting);
        coefficients_ = read_coefficient_set(
            node, ctx, tables_, hint, allowed,
            horizontal_ ? "a horizontal stabilizer makes drag and lift only; its moments come from r × F (eq. 2.62)"
                        : "a vertical stabilizer makes drag and side force only; its moments come from r × F (eq. 2.62)");
        uses_alpha_ = coefficients_.uses(CoefficientVariable::Kind::alpha);
        uses_beta_ = coefficients_.uses(CoefficientVariable::Kind::beta);
        if (!coefficients_.present(lifting))
            node.fail(std::string("a type=\"") + (horizontal_ ? "horizontal" : "vertical") +
                      "\" stabilizer needs a <" + coefficient_element[lifting] + "> coefficient");
        for (int axis = 0; axis < 3; ++axis)
            if (coefficients_.damps(axis))
                node.fail("a stabilizer takes no <damping> terms: its damping comes from its local velocity "
                          "V + Ω × r (eq. 2.50)");
        coefficients_.hold_constant_terms(ctx, tables_); // the elevator's or rudder's terms
        ground_.read(node, ctx, hint);
        compressibility_.read(node);
        wind_.read(node, ctx);

        const std::string prefix = "aero/" + name() + "/";
        loads_.declare(node, ctx, prefix);
        out_alpha_ = ctx.add_output(node, prefix + "alpha", dim::angle,
                                    horizontal_ ? "angle of attack of the surface, incidence and downwash included"
                                                : "local angle of attack at the aerodynamic centre");
        out_beta_ = ctx.add_output(node, prefix + "beta", dim::angle,
                                   horizontal_ ? "local sideslip angle at the aerodynamic centre"
                                               : "local sideslip: the fin's angle of attack in its own plane");
        out_airspeed_ = ctx.add_output(node, prefix + "airspeed", dim::velocity, "local airspeed");
        if (horizontal_)
            out_downwash_ = ctx.add_output(node, prefix + "downwash", dim::angle, "downwash angle ε = (∂ε/∂α)·α");
        out_lifting_ = ctx.add_output(node, prefix + (horizontal_ ? "lift-coefficient" : "side-coefficient"), dim::none,
                                      horizontal_ ? "lift coefficient" : "side-force coefficient (aerodynamic y)");
        out_drag_ = ctx.add_output(node, prefix + "drag-coefficient", dim::none, "drag coefficient");
    }

    void fill_cache(const double* signals, TableHint* hints, double* cache) const override
    {
        coefficients_.program.fill_cache(signals, tables_, hints, cache);
    }

    void evaluate(const FlightView& flight, const ComponentIo& io, ForceMoment& out) const override
    {
        // The horizontal tail's tables see its α through the downwash, the fin's through its β.
        const Vec3 wind = wind_.present() ? wind_.velocity_bas(io.signals) : Vec3::Zero();
        const LocalFlow flow = local_flow(flight, r_ac_, horizontal_ || uses_alpha_ || io.outputs_wanted,
                                          uses_beta_ || io.outputs_wanted, wind);
        CoefficientInputs in = coefficient_inputs(flow, io.signals);
        double downwash = 0.0;
        if (horizontal_) {
            // Eq. 2.61 (erratum): ε grows with the wing's angle of attack, taken at the body reference point.
            downwash = downwash_gradient_ * fast_atan2(flight.vel_air_bas.z(), flight.vel_air_bas.x());
            const double incidence =
                has_incidence_signal_ ? incidence_ + io.signals[incidence_signal_] : incidence_;
            const double alpha_h = flow.alpha + incidence - downwash;
            // remainder(a, 2π) is a itself within ±π: call it only to wrap.
            in.alpha = std::abs(alpha_h) <= std::numbers::pi ? alpha_h : std::remainder(alpha_h, 2.0 * std::numbers::pi);
            // The force is still turned by the α, β of V_AC (eq. 2.59): incidence and downwash change the
            // angle the tables see, not the air's direction, so lift stays normal to the air at any angle.
        }

        double coef[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
        coefficients_.add_to(in, tables_, io.hints, io.cache, coef);
        double ge_lift = 1.0, ge_drag = 1.0;
        ground_.factors(flight.height_agl, io.hints, ge_lift, ge_drag);
        coef[c_lift] *= ge_lift;
        coef[c_drag] *= ge_drag * compressibility_.drag_factor(flow.mach);

        if (horizontal_)
            apply_section_flow(flow, coef);
        // With no moment coefficients, eq. 2.60 reduces to eq. 2.62.
        out = arm_loads(flow, r_ac_, area_, coef);
        if (!io.outputs_wanted)
            return;
        loads_.write(io.signals, out);
        io.signals[out_alpha_] = in.alpha;
        io.signals[out_beta_] = flow.beta;
        io.signals[out_airspeed_] = flow.angles.airspeed;
        if (horizontal_)
            io.signals[out_downwash_] = downwash;
        io.signals[out_lifting_] = coef[horizontal_ ? c_lift : c_side];
        io.signals[out_drag_] = coef[c_drag];
    }

private:
    LocalWind wind_;
    bool horizontal_ = true;
    double area_ = 0.0, incidence_ = 0.0, downwash_gradient_ = 0.0;
    bool has_incidence_signal_ = false; // i_h = incidence_ + that signal
    SignalId incidence_signal_ = 0;
    bool uses_alpha_ = false, uses_beta_ = false; // by the coefficients
    Vec3 r_ac_ = Vec3::Zero();
    CoefficientTables tables_;
    CoefficientSet coefficients_;
    GroundEffect ground_;
    Compressibility compressibility_;
    LoadSignals loads_;
    SignalId out_alpha_ = 0, out_beta_ = 0, out_airspeed_ = 0, out_downwash_ = 0, out_lifting_ = 0, out_drag_ = 0;
};

} // namespace

void register_stabilizer(Registry& registry)
{
    registry.add(
        "stabilizer",
        [](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
            return std::make_unique<Stabilizer>(node, ctx);
        },
        "horizontal or vertical tail surface at its aerodynamic centre, moments from its arm (section 2.5.3)");
}

} // namespace kestrel
