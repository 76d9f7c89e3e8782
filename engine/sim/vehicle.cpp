#include "sim/vehicle.h"

#include "sim/derived_signals.h"

namespace kestrel {
namespace {

void read_inputs(const XmlNode& node, SignalCatalog& signals)
{
    for (const auto& s : node.children("signal")) {
        const std::string name = s.required_attribute("name");
        if (name.find('/') == std::string::npos)
            s.fail("input '" + name + "' needs a group, as in 'controls/" + name + "'");
        const auto unit_text = s.attribute("unit").value_or("");
        std::string why;
        const auto u = parse_unit(unit_text, &why);
        if (!u)
            s.fail(why);
        double initial = 0.0;
        if (s.attribute("initial"))
            initial = s.attribute_quantity("initial", u->dim, unit_text.empty() ? nullptr : unit_text.c_str());
        try {
            signals.add({name, u->dim, SignalAccess::input, initial, s.attribute("description").value_or("")});
        } catch (const std::invalid_argument& e) {
            s.fail(e.what());
        }
    }
}

// Which components run in RK4 stages 2-4 and what they read there. A component reads only signals
// declared above it, so one pass from the last component up settles every one: it runs there if it is
// not step-constant and has a force, a state or an output read by one that runs there.
void mark_stage_reads(Vehicle& vehicle, const std::vector<SignalId>& reads,
                      const std::vector<std::pair<std::size_t, std::size_t>>& component_reads)
{
    vehicle.read_in_stages.assign(vehicle.signals.size(), 0);
    const CoreSignals& cs = vehicle.core;
    for (std::size_t i = vehicle.components.size(); i-- > 0;) {
        Component& c = *vehicle.components[i];
        c.in_stages = !c.step_constant && (c.group() != ForceGroup::none || c.state_count > 0 ||
                                           any_output(c, vehicle.read_in_stages));
        if (!c.in_stages)
            continue;
        for (auto r = component_reads[i].first; r < component_reads[i].second; ++r) {
            const SignalId id = reads[r];
            vehicle.read_in_stages[id] = 1;
            if (id >= cs.first_derived && id <= cs.last_derived)
                vehicle.derived_inner_groups |= derived_group(cs, id);
        }
    }
}

} // namespace

std::size_t component_state_index(const Vehicle& vehicle, const XmlNode& where, const std::string& name)
{
    const auto& states = vehicle.component_state_info;
    for (std::size_t i = 0; i < states.size(); ++i)
        if (states[i].name == name)
            return i;
    std::string known;
    for (const auto& s : states)
        known += (known.empty() ? "" : ", ") + s.name;
    where.fail("the aircraft has no state '" + name + "'" +
               (known.empty() ? std::string("; it has no component states") : "; its states: " + known));
}

std::shared_ptr<const Vehicle> load_vehicle(const std::filesystem::path& path, const Registry& registry)
{
    XmlDocument doc(path);
    XmlNode root = doc.root("aircraft");
    auto vehicle = std::make_shared<Vehicle>();
    vehicle->file = path;
    vehicle->name = root.attribute("name").value_or(path.stem().string());
    vehicle->core = declare_core_signals(vehicle->signals);

    if (auto d = root.child("description"))
        d->accept_subtree();
    vehicle->mass = read_mass_properties(root.required_child("mass"));
    if (auto inputs = root.child("inputs"))
        read_inputs(*inputs, vehicle->signals);

    const auto components = root.child("components");
    BuildContext ctx(vehicle->signals);
    std::vector<std::pair<std::size_t, std::size_t>> component_reads; // each one's range of ctx.reads()
    // Constant over a step: the inputs (all declared by now), and the outputs of pure components that
    // are sampled or read only such signals (marked as each is built below).
    for (SignalId id = 0; id < vehicle->signals.size(); ++id)
        if (vehicle->signals.info(id).access == SignalAccess::input)
            ctx.mark_step_constant(id, true);
    if (components) {
        for (const auto& node : components->all_children()) {
            const std::string kind(node.name());
            const auto* factory = registry.find(kind);
            if (!factory) {
                std::string known;
                for (const auto& n : registry.names())
                    known += (known.empty() ? "<" : ", <") + n + ">";
                node.fail("unknown component <" + kind + ">; known components: " + known);
            }
            const std::string name = node.attribute("name").value_or(kind);
            for (const auto& other : vehicle->components)
                if (other->name() == name)
                    node.fail("a component named '" + name + "' already exists; give each a unique name");
            const auto reads_before = ctx.reads().size();
            const auto signals_before = vehicle->signals.size();
            const auto states_before = ctx.state_count();
            const auto hints_before = ctx.hint_count();
            const auto discrete_before = ctx.discrete_count();
            const auto held_before = ctx.held_count();
            auto component = (*factory)(node, ctx);
            component->state_offset = states_before;
            component->state_count = ctx.state_count() - states_before;
            component->hint_offset = hints_before;
            component->hint_count = ctx.hint_count() - hints_before;
            component->discrete_offset = discrete_before;
            component->discrete_count = ctx.discrete_count() - discrete_before;
            component->held_offset = held_before;
            component->held_count = ctx.held_count() - held_before;
            component->output_offset = static_cast<SignalId>(signals_before);
            component->output_count = static_cast<SignalId>(vehicle->signals.size() - signals_before);
            bool constant = component->pure() && component->state_count == 0;
            for (auto r = reads_before; r < ctx.reads().size() && !component->sampled(); ++r)
                constant = constant && ctx.step_constant(ctx.reads()[r]);
            component_reads.emplace_back(reads_before, ctx.reads().size());
            component->step_constant = constant;
            for (SignalId id = signals_before; id < vehicle->signals.size(); ++id)
                ctx.mark_step_constant(id, constant);
            vehicle->components.push_back(std::move(component));
        }
    }
    if (auto limits = root.child("limits"))
        vehicle->limits = read_limits(*limits);
    vehicle->component_state_info = ctx.states();
    vehicle->component_states = ctx.state_count();
    vehicle->component_hints = ctx.hint_count();
    vehicle->component_held = ctx.held_count();
    vehicle->needs_local_frame = ctx.local_frame_required() || !vehicle->limits.points.empty();
    for (SignalId id : ctx.derived_reads())
        vehicle->derived_stage_groups |= derived_group(vehicle->core, id);
    vehicle->derived_in_stage = vehicle->derived_stage_groups != 0;
    vehicle->read_by_components.assign(vehicle->signals.size(), 0);
    for (SignalId id : ctx.reads())
        vehicle->read_by_components[id] = 1;
    mark_stage_reads(*vehicle, ctx.reads(), component_reads);
    vehicle->every_signal.assign(vehicle->signals.size(), 1);
    vehicle->discrete_names = ctx.discrete_names();
    for (const auto& c : vehicle->components) {
        if (c->discrete_count > 0)
            vehicle->discrete_components.push_back(c.get());
        vehicle->variable_mass = vehicle->variable_mass || c->has_mass();
    }
    doc.check_all_used();
    return vehicle;
}

std::shared_ptr<const Vehicle> load_vehicle(const std::filesystem::path& path)
{
    Registry registry;
    register_builtin_components(registry);
    return load_vehicle(path, registry);
}

} // namespace kestrel
