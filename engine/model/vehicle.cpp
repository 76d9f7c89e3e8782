#include "model/vehicle.h"

#include "signals/core_signals.h"
#include "xml/diagnostics.h"

namespace kestrel {

// The loader's access to what BuildContext keeps from components.
struct VehicleLoader {
    static void mark_step_constant(BuildContext& ctx, SignalId id, bool constant) { ctx.mark_step_constant(id, constant); }
};

namespace {

void read_inputs(const XmlNode& node, SignalCatalog& signals, Diagnostics* diag)
{
    for (const auto& s : node.children("signal")) recover_element(diag, s, [&] {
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
    });
}

// Which components run in RK4 stages 2-4 and what they read there. A component reads only signals
// declared above it, so one pass from the last component up settles every one: it runs there if it is
// not step-constant and has loads, a state of its own, a shaft link or an output read by one that runs
// there.
void mark_stage_reads(Vehicle& vehicle, const std::vector<SignalId>& reads,
                      const std::vector<std::pair<std::size_t, std::size_t>>& component_reads)
{
    vehicle.read_in_stages.assign(vehicle.signals.size(), 0);
    const CoreSignals& cs = vehicle.core;
    for (std::size_t i = vehicle.components.size(); i-- > 0;) {
        ComponentLayout& c = vehicle.layout[i];
        c.in_stages = !c.step_constant &&
                      (vehicle.components[i]->loads() != Loads::none || c.state_count > c.shaft_count ||
                       c.link_count > 0 || any_output(c, vehicle.read_in_stages));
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
    fail_unknown_name(where, name, "the aircraft has no state '" + name + "'" +
                                       (known.empty() ? std::string("; it has no component states")
                                                      : "; its states: " + known));
}

// The aircraft in `doc`, whose file is `path` (Vehicle::file, and the name when it has none). With
// `diag`, each top-level element and each component is read on its own (xml/diagnostics.h).
static std::shared_ptr<const Vehicle> load_document(XmlDocument& doc, const std::filesystem::path& path,
                                                    const Registry& registry, Diagnostics* diag)
{
    XmlNode root = doc.root("aircraft");
    auto vehicle = std::make_shared<Vehicle>();
    vehicle->file = path;
    vehicle->name = root.attribute("name").value_or(path.stem().string());
    vehicle->core = declare_core_signals(vehicle->signals);

    recover_child(diag, root, "description", [&] {
        if (auto d = root.child("description"))
            d->accept_subtree();
    });
    recover_child(diag, root, "mass", [&] { vehicle->mass = read_mass_properties(root.required_child("mass")); });
    recover_child(diag, root, "inputs", [&] {
        if (auto inputs = root.child("inputs"))
            read_inputs(*inputs, vehicle->signals, diag);
    });

    std::optional<XmlNode> components;
    bool all_built = recover_child(diag, root, "components", [&] { components = root.child("components"); });
    BuildContext ctx(vehicle->signals, vehicle->mass);
    std::vector<std::pair<std::size_t, std::size_t>> component_reads; // each one's range of ctx.reads()
    std::vector<XmlNode> shaft_nodes; // where each shaft was declared
    // Constant over a step: the inputs (all declared by now), and the outputs of pure components that
    // are sampled or read only such signals (marked as each is built below).
    for (SignalId id = 0; id < vehicle->signals.size(); ++id)
        if (vehicle->signals.info(id).access == SignalAccess::input)
            VehicleLoader::mark_step_constant(ctx, id, true);
    if (components) {
        for (const auto& node : components->all_children()) all_built &= recover_element(diag, node, [&] {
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
            ComponentLayout at;
            at.output_offset = static_cast<SignalId>(vehicle->signals.size());
            at.state_offset = ctx.state_count();
            at.hint_offset = ctx.hint_count();
            at.discrete_offset = ctx.discrete_count();
            at.cache_offset = ctx.cache_count();
            at.link_offset = ctx.link_count();
            const auto shafts_at = ctx.shaft_count();
            auto component = (*factory)(node, ctx);
            at.state_count = ctx.state_count() - at.state_offset;
            at.hint_count = ctx.hint_count() - at.hint_offset;
            at.discrete_count = ctx.discrete_count() - at.discrete_offset;
            at.cache_count = ctx.cache_count() - at.cache_offset;
            at.link_count = ctx.link_count() - at.link_offset;
            at.shaft_count = ctx.shaft_count() - shafts_at;
            at.output_count = static_cast<SignalId>(vehicle->signals.size() - at.output_offset);
            // Derived from the declarations: a signal map is given no view of the flight and no state,
            // so what it reads is all it depends on.
            const bool signal_map = component->needs() == Needs::signals;
            if (signal_map && (at.state_count > 0 || at.link_count > 0 || component->loads() != Loads::none))
                node.fail("internal: <" + kind + "> needs signals alone but declared states, shafts or loads");
            bool constant = signal_map;
            for (auto r = reads_before; r < ctx.reads().size() && !component->sampled(); ++r)
                constant = constant && ctx.step_constant(ctx.reads()[r]);
            at.step_constant = constant;
            component_reads.emplace_back(reads_before, ctx.reads().size());
            for (SignalId id = at.output_offset; id < vehicle->signals.size(); ++id)
                VehicleLoader::mark_step_constant(ctx, id, constant);
            vehicle->components.push_back(std::move(component));
            vehicle->layout.push_back(at);
            shaft_nodes.insert(shaft_nodes.end(), at.shaft_count, node);
        });
    }
    // Checks over all the components: with one left out, a shaft may turn nothing only because its engine failed.
    if (!all_built && !ctx.shafts().empty())
        diag->skip();
    for (std::size_t k = 0; k < ctx.shafts().size() && all_built; ++k) {
        const auto& shaft = ctx.shafts()[k];
        if (shaft.links.empty())
            shaft_nodes[k].fail("shaft '" + shaft.name + "' turns nothing: attach an engine, propeller or rotor to it "
                                "with shaft=\"" + shaft.name + "\" below it");
        if (!shaft.rotor.empty() && !shaft.has_engine)
            shaft_nodes[k].fail("shaft '" + shaft.name + "' turns " + shaft.rotor + " but no engine drives it: attach a "
                                "<turboshaft> (or <piston_engine>) with shaft=\"" + shaft.name + "\" below it");
        if (!(shaft.inertia > 0.0))
            shaft_nodes[k].fail("shaft '" + shaft.name + "' has no inertia: give an <inertia> to it or to a "
                                "component on it");
    }
    recover_child(diag, root, "limits", [&] {
        if (auto limits = root.child("limits"))
            vehicle->limits = read_limits(*limits);
    });
    vehicle->component_state_info = ctx.states();
    vehicle->component_states = ctx.state_count();
    vehicle->component_hints = ctx.hint_count();
    vehicle->component_cache = ctx.cache_count();
    vehicle->component_links = ctx.link_count();
    vehicle->shafts = ctx.shafts();
    vehicle->max_step = ctx.max_step();
    vehicle->max_step_reason = ctx.max_step_reason();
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
    for (std::size_t i = 0; i < vehicle->components.size(); ++i) {
        if (vehicle->layout[i].discrete_count > 0)
            vehicle->discrete_components.push_back(i);
        vehicle->variable_mass = vehicle->variable_mass || vehicle->components[i]->has_mass();
    }
    if (diag)
        doc.check_all_used(*diag);
    else
        doc.check_all_used();
    return vehicle;
}

std::shared_ptr<const Vehicle> load_vehicle(const std::filesystem::path& path, const Registry& registry)
{
    XmlDocument doc(path);
    return load_document(doc, path, registry, nullptr);
}

std::shared_ptr<const Vehicle> load_vehicle(const std::filesystem::path& path, const Registry& registry,
                                            const std::vector<XmlEdit>& edits)
{
    XmlDocument doc(path, edits);
    return load_document(doc, path, registry, nullptr);
}

std::shared_ptr<const Vehicle> load_vehicle_text(const std::string& xml, const std::string& display_name,
                                                 const Registry& registry)
{
    XmlDocument doc = XmlDocument::from_text(xml, display_name);
    return load_document(doc, display_name, registry, nullptr);
}

std::shared_ptr<const Vehicle> load_vehicle(const std::filesystem::path& path, const Registry& registry,
                                            Diagnostics& diagnostics)
{
    try {
        XmlDocument doc(path);
        return load_document(doc, path, registry, &diagnostics);
    } catch (const LoadError& e) { // the file, its XML or its root: nothing more can be read
        diagnostics.add(e);
        return nullptr;
    }
}

std::shared_ptr<const Vehicle> load_vehicle_text(const std::string& xml, const std::string& display_name,
                                                 const Registry& registry, Diagnostics& diagnostics)
{
    try {
        XmlDocument doc = XmlDocument::from_text(xml, display_name);
        return load_document(doc, display_name, registry, &diagnostics);
    } catch (const LoadError& e) {
        diagnostics.add(e);
        return nullptr;
    }
}

std::shared_ptr<const Vehicle> load_vehicle(const std::filesystem::path& path)
{
    Registry registry;
    register_builtin_components(registry);
    return load_vehicle(path, registry);
}

} // namespace kestrel
