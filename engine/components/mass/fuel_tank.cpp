// <fuel_tank>: fuel as point masses whose contents are continuous states, drained by fuel-flow signals.
//
// A tank is one compartment, or several <compartment>s that feed together (the Cessna's left and right
// wing tanks with the selector on BOTH). Each flow the tank draws is split equally between the
// compartments that still hold fuel, so when one runs dry the others take its share. The compartments
// must be in one element: a component sees only the signals of the components above it within a
// stage, so two separate tanks could not know each other's contents without lagging a stage behind.
#include "components/mass/mass_items.h"

#include <algorithm>
#include <sstream>

namespace kestrel {
namespace {

struct Compartment {
    Vec3 location_bas = Vec3::Zero();
    double capacity = 0.0, initial = 0.0;
    SignalId out_contents = 0, out_flow = 0, out_empty = 0;
};

struct Draw {
    SignalId flow = 0;         // the demand, e.g. propulsion/engine/fuel-flow [kg/s]
    SignalId out_supplied = 0; // what the tank delivers of it
};

std::string kg(double v)
{
    std::ostringstream out;
    out << v << " kg";
    return out.str();
}

std::vector<std::string> split_words(const std::string& text)
{
    std::istringstream in(text);
    std::vector<std::string> out;
    for (std::string w; in >> w;)
        out.push_back(w);
    return out;
}

class FuelTank final : public Component {
public:
    FuelTank(const XmlNode& node, BuildContext& ctx)
        : Component("fuel_tank", node.attribute("name").value_or("fuel_tank"), Loads::none)
    {
        const auto parts = node.children("compartment");
        if (parts.empty()) {
            read_compartment(node, name(), ctx);
        } else {
            for (const char* own : {"location", "capacity", "contents"})
                if (const auto wrong = node.child(own))
                    wrong->fail(std::string("<") + own + "> belongs in each <compartment> when the tank has compartments");
            for (const auto& p : parts)
                read_compartment(p, p.required_attribute("name"), ctx);
        }
        std::vector<BuildContext::StateInfo> states;
        for (const auto& n : names_)
            states.push_back({"fuel/" + n + "/mass", dim::mass});
        ctx.add_states(states);

        for (const auto& flow_name : split_words(node.attribute("flow").value_or(""))) {
            Draw d;
            d.flow = ctx.read_signal(node, flow_name);
            const SignalInfo& info = ctx.info(d.flow);
            if (info.dim != dim::mass_flow)
                node.fail("flow '" + flow_name + "' is a signal of " + describe(info.dim) +
                          "; expected a mass flow such as kg/s");
            for (const auto& other : draws_)
                if (other.flow == d.flow)
                    node.fail("flow '" + flow_name + "' is listed twice");
            // Two tanks drawing one flow would each burn all of it: the fuel would be counted twice.
            const std::string supplied = "fuel/supplied/" + flow_name;
            if (const SignalInfo* taken = ctx.existing(supplied))
                node.fail("flow '" + flow_name + "' is already drawn by another tank (" +
                          taken->description +
                          "); tanks that feed one flow together go in one <fuel_tank> as <compartment>s");
            d.out_supplied = ctx.add_output(node, supplied, dim::mass_flow,
                                            "the part of " + flow_name + " that <fuel_tank name=\"" + name() +
                                                "\"> supplies (0 once it is dry)");
            draws_.push_back(d);
        }
        out_total_ = ctx.add_output(node, "fuel/" + name() + "/total", dim::mass,
                                    "fuel in all compartments of this tank");
    }

    void evaluate(const FlightView&, const ComponentIo& io, ForceMoment&) const override
    {
        double* sig = io.signals;
        const std::size_t n = parts_.size();
        std::size_t wet = 0;
        for (std::size_t i = 0; i < n; ++i)
            wet += io.x[i] > 0.0 ? 1 : 0;
        // Each flow is split equally between the compartments that hold fuel; a negative demand is none.
        double drain_each = 0.0;
        for (const auto& d : draws_)
            drain_each += wet > 0 ? std::max(sig[d.flow], 0.0) / static_cast<double>(wet) : 0.0;
        // Clamped at empty: a dry compartment supplies nothing and its contents stay put.
        for (std::size_t i = 0; i < n; ++i)
            io.xdot[i] = io.x[i] > 0.0 ? -drain_each : 0.0;
        if (!io.outputs_wanted)
            return;
        for (const auto& d : draws_)
            sig[d.out_supplied] = wet > 0 ? std::max(sig[d.flow], 0.0) : 0.0;
        double total = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const bool has_fuel = io.x[i] > 0.0;
            const double contents = std::max(io.x[i], 0.0);
            total += contents;
            sig[parts_[i].out_contents] = contents;
            sig[parts_[i].out_flow] = has_fuel ? drain_each : 0.0;
            sig[parts_[i].out_empty] = has_fuel ? 0.0 : 1.0;
        }
        sig[out_total_] = total;
    }

    bool has_mass() const override { return true; }
    void add_mass(const double* x, const double*, MassSum& sum) const override
    {
        for (std::size_t i = 0; i < parts_.size(); ++i)
            sum.add_point(std::max(x[i], 0.0), parts_[i].location_bas);
    }

    void initial_state(double* x) const override
    {
        for (std::size_t i = 0; i < parts_.size(); ++i)
            x[i] = parts_[i].initial;
    }

private:
    void read_compartment(const XmlNode& node, const std::string& part_name, BuildContext& ctx)
    {
        Compartment c;
        c.location_bas = node.required_child("location").vector3(dim::length);
        const auto cap = node.required_child("capacity");
        c.capacity = cap.quantity(dim::mass);
        if (!(c.capacity > 0.0))
            cap.fail("the capacity must be positive, got " + kg(c.capacity));
        c.initial = c.capacity;
        if (const auto contents = node.child("contents")) {
            c.initial = contents->quantity(dim::mass);
            if (!(c.initial >= 0.0))
                contents->fail("the contents must not be negative, got " + kg(c.initial));
            if (c.initial > c.capacity)
                contents->fail("the contents (" + kg(c.initial) + ") exceed the capacity (" + kg(c.capacity) + ")");
        }
        const std::string p = "fuel/" + part_name + "/";
        c.out_contents = ctx.add_output(node, p + "contents", dim::mass, "fuel in this compartment");
        c.out_flow = ctx.add_output(node, p + "flow", dim::mass_flow, "fuel drawn from this compartment");
        c.out_empty = ctx.add_output(node, p + "empty", dim::none, "1 when this compartment is dry, else 0");
        parts_.push_back(c);
        names_.push_back(part_name);
    }

    std::vector<Compartment> parts_;
    std::vector<std::string> names_; // for the state names, at load only
    std::vector<Draw> draws_;
    SignalId out_total_ = 0;
};

} // namespace

void register_fuel_tank(Registry& registry)
{
    registry.add(
        "fuel_tank",
        [](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
            return std::make_unique<FuelTank>(node, ctx);
        },
        "fuel as point masses whose contents are states, drained by fuel-flow signals split between compartments");
}

} // namespace kestrel
