#include "components/registry.h"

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

SignalId BuildContext::read_signal(const XmlNode& where, const std::string& name) const
{
    const auto id = signals_.find(name);
    if (!id)
        where.fail(unknown_signal_message(signals_, name) +
                   "; a component reads only signals declared above it (core signals, <inputs>, earlier components)");
    if (!signals_.info(*id).component_readable)
        where.fail("signal '" + name + "' is computed from what the components return, so a component would read"
                   " the previous evaluation's value");
    if (signals_.info(*id).derived)
        derived_reads_.push_back(*id);
    reads_.push_back(*id);
    return *id;
}

std::uint32_t BuildContext::add_states(const std::vector<StateInfo>& states)
{
    const auto first = state_count();
    states_.insert(states_.end(), states.begin(), states.end());
    return first;
}

std::uint32_t BuildContext::add_discrete_states(const std::vector<std::string>& names)
{
    const auto first = discrete_count();
    discrete_names_.insert(discrete_names_.end(), names.begin(), names.end());
    return first;
}

std::uint32_t BuildContext::add_hints(std::uint32_t count)
{
    const auto first = hints_;
    hints_ += count;
    return first;
}

std::uint32_t BuildContext::add_held(std::uint32_t count)
{
    const auto first = held_;
    held_ += count;
    return first;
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
