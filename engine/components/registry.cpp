#include "components/registry.h"

#include "xml/diagnostics.h"

#include <cmath>
#include <stdexcept>

namespace kestrel {

SignalId BuildContext::add_output(const XmlNode& where, const std::string& name, const Dimension& dim,
                                  std::string description)
{
    try {
        return signals_.add({name, dim, SignalAccess::computed, 0.0, std::move(description)});
    } catch (const std::invalid_argument& e) {
        where.fail(e.what());
    }
}

SignalId BuildContext::read_signal(const XmlNode& where, const std::string& name)
{
    const auto id = signals_.find(name);
    if (!id)
        fail_unknown_name(where, name,
                          unknown_signal_message(signals_, name) + "; a component reads only signals declared above "
                                                                   "it (core signals, <inputs>, earlier components)");
    if (!signals_.info(*id).component_readable)
        where.fail("signal '" + name + "' is computed from what the components return, so a component would read"
                   " the previous evaluation's value");
    if (signals_.info(*id).derived)
        derived_reads_.push_back(*id);
    reads_.push_back(*id);
    return *id;
}

void BuildContext::add_states(const std::vector<StateInfo>& states)
{
    states_.insert(states_.end(), states.begin(), states.end());
}

void BuildContext::add_discrete_states(const std::vector<std::string>& names)
{
    discrete_names_.insert(discrete_names_.end(), names.begin(), names.end());
}

void BuildContext::limit_step(double max_step, std::string why)
{
    if (max_step < max_step_) {
        max_step_ = max_step;
        max_step_reason_ = std::move(why);
    }
}

void BuildContext::add_shaft(const XmlNode& where, const std::string& name, const ShaftSpec& spec)
{
    for (const Shaft& s : shafts_)
        if (s.name == name)
            where.fail("a shaft named '" + name + "' already exists");
    if (!(spec.inertia >= 0.0) || !std::isfinite(spec.inertia))
        where.fail("a shaft's inertia must be finite and not negative");
    Shaft s;
    s.name = name;
    s.state = state_count();
    s.inertia = spec.inertia;
    s.spin_bas = spec.spin_bas;
    s.spin_moment_bas = spec.inertia * spec.spin_bas;
    states_.push_back({spec.prefix + "speed", dim::angular_velocity});
    s.out_acceleration = add_output(where, spec.prefix + "acceleration", dim::angular_velocity / dim::time,
                                    "dω/dt of the shaft, from the torques on it");
    for (int i = 0; i < 3; ++i)
        s.out_moment[i] = add_output(where, spec.prefix + "moment-" + "lmn"[i], dim::moment,
                                     "the reaction of the shaft's spinning parts on the airframe, −(dh/dt + Ω × h)");
    // Written after every component's loads, so no component can read them within an evaluation (as the
    // load totals); the evaluations that outputs see write them.
    for (SignalId id : {s.out_acceleration, s.out_moment[0], s.out_moment[1], s.out_moment[2]})
        signals_.mutable_info(id).component_readable = false;
    shafts_.push_back(std::move(s));
}

void BuildContext::attach_shaft(const XmlNode& where, const std::string& shaft, const ShaftAttachment& a)
{
    for (Shaft& s : shafts_) {
        if (s.name != shaft)
            continue;
        if (!(a.gear_ratio > 0.0) || !std::isfinite(a.gear_ratio))
            where.fail("the gear ratio to shaft '" + shaft + "' must be positive and finite");
        if (!(a.inertia >= 0.0) || !std::isfinite(a.inertia))
            where.fail("the inertia on shaft '" + shaft + "' must be finite and not negative");
        s.inertia += a.gear_ratio * a.gear_ratio * a.inertia;
        s.spin_moment_bas += a.gear_ratio * a.inertia * a.spin_bas.value_or(s.spin_bas);
        s.links.emplace_back(links_++, a.gear_ratio);
        s.has_engine = s.has_engine || a.role == ShaftAttachment::Role::engine;
        if (a.role == ShaftAttachment::Role::rotor && s.rotor.empty())
            s.rotor = where.path();
        return;
    }
    std::string known;
    for (const Shaft& s : shafts_)
        known += (known.empty() ? "" : ", ") + s.name;
    fail_unknown_name(where, shaft,
                      "no shaft named '" + shaft + "' is declared above this component" +
                          (known.empty() ? std::string("; declare it with <shaft name=\"" + shaft + "\">")
                                         : "; shafts: " + known));
}

void Registry::add(const std::string& element, ComponentFactory factory, std::string summary)
{
    if (!entries_.emplace(element, Entry{std::move(factory), std::move(summary)}).second)
        throw std::invalid_argument("component kind <" + element + "> is registered twice");
}

const ComponentFactory* Registry::find(const std::string& element) const
{
    const auto it = entries_.find(element);
    return it == entries_.end() ? nullptr : &it->second.factory;
}

std::vector<std::string> Registry::names() const
{
    std::vector<std::string> out;
    for (const auto& [name, entry] : entries_)
        out.push_back(name);
    return out;
}

const std::string& Registry::summary(const std::string& element) const { return entries_.at(element).summary; }

} // namespace kestrel
