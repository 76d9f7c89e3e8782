// The names of everything a script, an output or a component may read or write, each resolved once,
// at load, to a slot in a simulation's flat array of doubles. The step loop never sees a string.
#pragma once

#include "xml/units.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace kestrel {

using SignalId = std::uint32_t;

enum class SignalAccess {
    computed, // written by the engine every evaluation; read-only to scripts
    input,    // written by scripts and events, held between steps (controls, switches)
};

struct SignalInfo {
    std::string name;
    Dimension dim;
    SignalAccess access = SignalAccess::computed;
    double initial = 0.0; // SI
    std::string description;
    // False for signals computed after the components (force totals, gravity): a component reading them
    // would see the previous evaluation's value.
    bool component_readable = true;
    // Derived signals are computed only when read, unless a component reads one (then at every stage).
    bool derived = false;
};

class SignalCatalog {
public:
    // Adds a signal; throws std::invalid_argument when the name is taken or malformed.
    SignalId add(SignalInfo info);

    std::optional<SignalId> find(std::string_view name) const;
    const SignalInfo& info(SignalId id) const { return signals_[id]; }
    SignalInfo& mutable_info(SignalId id) { return signals_[id]; }
    std::size_t size() const { return signals_.size(); }
    const std::vector<SignalInfo>& all() const { return signals_; }

    // Up to `count` known names closest to `name` (edit distance), for "did you mean" messages.
    std::vector<std::string> closest(std::string_view name, std::size_t count = 3) const;

private:
    std::vector<SignalInfo> signals_;
    std::unordered_map<std::string, SignalId> index_;
};

// Formats "unknown signal 'x'; closest known: a, b, c".
std::string unknown_signal_message(const SignalCatalog& catalog, std::string_view name);

} // namespace kestrel
