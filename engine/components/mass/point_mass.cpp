// <point_mass>: crew, passengers, baggage. A mass at a location, fixed (<mass>) or driven by an input
// signal (mass="payload/pilot"), added with eq. 2.210 with I_0 = 0.
#include "components/mass/mass_items.h"

#include <algorithm>

namespace kestrel {
namespace {

class PointMass final : public SignalMap {
public:
    PointMass(const XmlNode& node, BuildContext& ctx)
        : SignalMap("point_mass", node.attribute("name").value_or("point_mass"))
    {
        location_bas_ = node.required_child("location").vector3(dim::length);
        const auto signal = node.attribute("mass");
        const auto fixed = node.child("mass");
        if (signal && fixed)
            node.fail("give the mass either as attribute mass=\"signal\" or as a <mass> element, not both");
        if (!signal && !fixed)
            node.fail("missing the mass: give a <mass> element or attribute mass=\"an input signal\"");
        if (fixed) {
            mass_ = fixed->quantity(dim::mass);
            if (!(mass_ >= 0.0))
                fixed->fail("a point mass must not be negative, got " + std::to_string(mass_) + " kg");
        } else {
            from_signal_ = true;
            signal_ = ctx.read_signal(node, *signal);
            const SignalInfo& info = ctx.info(signal_);
            if (info.dim != dim::mass)
                node.fail("mass=\"" + *signal + "\" is a signal of " + describe(info.dim) + "; expected a mass");
            // The mass is read at the start of each step; only an input holds its value between steps.
            if (info.access != SignalAccess::input)
                node.fail("mass=\"" + *signal + "\" must name an input signal declared in <inputs>");
            if (!(info.initial >= 0.0))
                node.fail("mass=\"" + *signal + "\" starts negative (initial " + std::to_string(info.initial) +
                          " kg); a point mass must not be negative");
        }
        out_mass_ = ctx.add_output(node, "mass/" + name() + "/mass", dim::mass,
                                   "this point mass as added to the body (a negative input counts as zero)");
    }

    void evaluate_signals(double* signals, const double*, TableHint*) const override
    {
        signals[out_mass_] = mass(signals);
    }

    bool has_mass() const override { return true; }
    bool mass_from_inputs() const override { return true; }
    void add_mass(const double*, const double* signals, MassSum& sum) const override
    {
        sum.add_point(mass(signals), location_bas_);
    }

private:
    double mass(const double* signals) const { return from_signal_ ? std::max(signals[signal_], 0.0) : mass_; }

    Vec3 location_bas_ = Vec3::Zero();
    double mass_ = 0.0;
    bool from_signal_ = false;
    SignalId signal_ = 0, out_mass_ = 0;
};

} // namespace

void register_point_mass(Registry& registry)
{
    registry.add(
        "point_mass",
        [](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
            return std::make_unique<PointMass>(node, ctx);
        },
        "a mass at a location (crew, passengers, baggage), fixed or set by an input signal");
}

} // namespace kestrel
