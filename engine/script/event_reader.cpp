#include "script/event_reader.h"

#include "script/trim_reader.h"
#include "xml/diagnostics.h"

#include <stdexcept>

namespace kestrel {
namespace {

bool is_signal_name(std::string_view name) { return name.find('/') != std::string_view::npos || name == "time"; }

// The target of an action: an input signal, or a script variable.
ValueRef read_target(const XmlNode& a, const Vehicle& vehicle, const std::vector<VariableSpec>& variables)
{
    const std::string name = a.required_attribute("signal");
    std::string why;
    const auto r = make_resolver(vehicle, variables)(name, why);
    if (!r)
        fail_unknown_name(a, name, is_signal_name(name) ? why : "'" + name + "' is neither a signal (names have a '/')"
                                                                              " nor a script <variable>");
    if (r->kind == ValueRef::Kind::signal && vehicle.signals.info(r->index).access != SignalAccess::input)
        a.fail("signal '" + name + "' is computed by the engine and cannot be set; inputs are declared in the"
                                   " aircraft's <inputs>");
    return *r;
}

EventAction read_action(const XmlNode& a, const Vehicle& vehicle, const std::vector<VariableSpec>& variables)
{
    EventAction act;
    const std::string kind(a.name());
    if (kind == "set" || kind == "ramp" || kind == "approach" || kind == "increment") {
        act.target = read_target(a, vehicle, variables);
        const Dimension& d = act.target.dim;
        if (kind == "set") {
            act.kind = EventAction::Kind::set;
            if (const auto from = a.attribute("from")) {
                // "Hold what you have": the target takes the source's value when the event fires.
                if (a.attribute("value"))
                    a.fail("a <set> takes a value or a signal to copy (from), not both");
                std::string why;
                act.source = make_resolver(vehicle, variables)(*from, why);
                if (!act.source)
                    fail_unknown_name(a, *from, why);
                if (!(act.source->dim == d))
                    a.fail("from=\"" + *from + "\" is " + describe(act.source->dim) + ", but '" +
                           a.required_attribute("signal") + "' is " + describe(d));
            } else {
                act.value = a.attribute_quantity("value", d);
            }
        } else if (kind == "ramp") {
            act.kind = EventAction::Kind::ramp;
            act.value = a.attribute_quantity("to", d);
            act.duration = a.attribute_quantity("duration", dim::time);
            if (!(act.duration > 0.0))
                a.fail("a ramp's duration must be positive");
        } else if (kind == "approach") {
            act.kind = EventAction::Kind::approach;
            act.value = a.attribute_quantity("to", d);
            act.duration = a.attribute_quantity("time_constant", dim::time);
            if (!(act.duration > 0.0))
                a.fail("an approach's time_constant must be positive");
        } else {
            act.kind = EventAction::Kind::increment;
            act.value = a.attribute_quantity("by", d);
        }
        return act;
    }
    if (kind == "notify") {
        act.kind = EventAction::Kind::notify;
        act.message = a.attribute("message").value_or("");
        for (const auto& s : a.children("signal")) {
            OutputColumn col;
            const std::string name = s.required_attribute("name");
            const auto id = vehicle.signals.find(name);
            if (!id)
                fail_unknown_name(s, name, unknown_signal_message(vehicle.signals, name));
            col.signal = *id;
            col.unit = s.attribute("unit") ? s.unit(vehicle.signals.info(*id).dim, nullptr)
                                           : Unit{1.0, 0.0, vehicle.signals.info(*id).dim};
            col.header = name + (s.attribute("unit") ? " [" + *s.attribute("unit") + "]" : "");
            act.shown.push_back(col);
        }
        return act;
    }
    if (kind == "trim") {
        act.kind = EventAction::Kind::trim;
        act.trim = read_trim(a, vehicle);
        return act;
    }
    if (kind == "end") {
        act.kind = EventAction::Kind::end;
        return act;
    }
    a.fail("unknown action <" + kind + ">; expected <set>, <ramp>, <approach>, <increment>, <notify>, <trim> or <end>");
}

} // namespace

std::vector<VariableSpec> read_variables(const XmlNode& root, const Vehicle& vehicle, Diagnostics* diag)
{
    std::vector<VariableSpec> vars;
    for (const auto& v : root.children("variable")) recover_element(diag, v, [&] {
        VariableSpec spec;
        spec.name = v.required_attribute("name");
        if (spec.name.empty() || is_signal_name(spec.name) || spec.name == "and" || spec.name == "or" ||
            spec.name == "not")
            v.fail("a variable's name may not contain '/' (that is how signals are named) nor be and/or/not/time");
        for (const auto& other : vars)
            if (other.name == spec.name)
                v.fail("variable '" + spec.name + "' is declared twice");
        const auto unit_text = v.attribute("unit").value_or("");
        std::string why;
        const auto u = parse_unit(unit_text, &why);
        if (!u)
            v.fail(why);
        spec.dim = u->dim;
        if (v.attribute("value"))
            spec.initial =
                v.attribute_quantity("value", spec.dim, unit_text.empty() ? nullptr : unit_text.c_str());
        vars.push_back(spec);
    });
    (void)vehicle;
    return vars;
}

NameResolver make_resolver(const Vehicle& vehicle, const std::vector<VariableSpec>& variables)
{
    return [&vehicle, &variables](std::string_view name, std::string& why) -> std::optional<ValueRef> {
        ValueRef r;
        if (const auto id = vehicle.signals.find(name)) {
            r.kind = ValueRef::Kind::signal;
            r.index = *id;
            r.dim = vehicle.signals.info(*id).dim;
            return r;
        }
        for (std::size_t i = 0; i < variables.size(); ++i)
            if (variables[i].name == name) {
                r.kind = ValueRef::Kind::variable;
                r.index = static_cast<std::uint32_t>(i);
                r.dim = variables[i].dim;
                return r;
            }
        why = is_signal_name(name) ? unknown_signal_message(vehicle.signals, name)
                                   : "'" + std::string(name) + "' is neither a signal nor a declared <variable>";
        return std::nullopt;
    };
}

Condition read_condition(const XmlNode& node, const char* attr, const NameResolver& resolve)
{
    const std::string text = node.required_attribute(attr);
    std::string unknown; // the name that did not resolve, if that was the error
    const NameResolver noting = [&](std::string_view name, std::string& why) {
        auto r = resolve(name, why);
        if (!r)
            unknown = name;
        return r;
    };
    try {
        return Condition::parse(text, noting);
    } catch (const std::invalid_argument& e) {
        if (!unknown.empty())
            fail_unknown_name(node, unknown, e.what());
        node.fail(e.what());
    }
}

EventSpec read_event(const XmlNode& node, const Vehicle& vehicle, const std::vector<VariableSpec>& variables)
{
    EventSpec e;
    e.line = node.line();
    e.name = node.attribute("name").value_or("event at line " + std::to_string(node.line()));
    const bool timed = node.attribute("time").has_value();
    const bool conditional = node.attribute("when").has_value();
    if (timed == conditional)
        node.fail("an <event> needs either time=\"…\" or when=\"…\"");
    if (timed)
        e.time = node.attribute_quantity("time", dim::time);
    else
        e.when = read_condition(node, "when", make_resolver(vehicle, variables));
    e.repeat = node.choice_attribute("repeat", {"true", "false"}, "false") == "true";
    if (e.repeat && timed)
        node.fail("repeat=\"true\" goes with a condition (when=\"…\"); a time happens once");
    if (node.attribute("delay")) {
        e.delay = node.attribute_quantity("delay", dim::time);
        if (!(e.delay >= 0.0))
            node.fail("delay must not be negative");
    }
    for (const auto& a : node.all_children())
        e.actions.push_back(read_action(a, vehicle, variables));
    if (e.actions.empty())
        node.fail("an <event> needs at least one action (<set>, <ramp>, <approach>, <increment>, <notify>, <end>)");
    return e;
}

} // namespace kestrel
