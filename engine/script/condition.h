// Conditions of script events: comparisons of signals, script variables and constants with units,
// joined by and / or / not and parentheses, e.g.
//   velocity/calibrated-airspeed >= 55 kt and not (position/height-agl > 1000 ft)
// Names resolve and dimensions are checked once, at load; evaluation reads slots only.
#pragma once

#include "signals/signal_catalog.h"
#include "xml/units.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kestrel {

// What a name in a condition or an action refers to.
struct ValueRef {
    enum class Kind : std::uint8_t { signal, variable, constant } kind = Kind::constant;
    std::uint32_t index = 0; // SignalId or variable index
    double value = 0.0;      // constant, SI
    Dimension dim;
};

// Resolves a name to a signal or script variable; returns nullopt (with `why`) for an unknown name.
using NameResolver = std::function<std::optional<ValueRef>(std::string_view name, std::string& why)>;

class Condition {
public:
    enum class Compare : std::uint8_t { lt, le, gt, ge, eq, ne };

    // Parses `text`; throws std::invalid_argument with a message that quotes the offending part.
    static Condition parse(std::string_view text, const NameResolver& resolve);

    // `value(ref)` gives the current SI value of a signal or variable.
    template <class Read>
    bool evaluate(const Read& value) const
    {
        return eval(root_, value);
    }

    // Every signal the condition reads.
    std::vector<SignalId> signals() const;
    const std::string& text() const { return text_; }

private:
    struct Node {
        enum class Op : std::uint8_t { compare, all, any, negate } op = Op::compare;
        Compare cmp = Compare::lt;
        ValueRef a, b;
        std::uint32_t left = 0, right = 0;
    };

    template <class Read>
    bool eval(std::uint32_t i, const Read& value) const
    {
        const Node& n = nodes_[i];
        switch (n.op) {
        case Node::Op::all: return eval(n.left, value) && eval(n.right, value);
        case Node::Op::any: return eval(n.left, value) || eval(n.right, value);
        case Node::Op::negate: return !eval(n.left, value);
        case Node::Op::compare: break;
        }
        const double a = n.a.kind == ValueRef::Kind::constant ? n.a.value : value(n.a);
        const double b = n.b.kind == ValueRef::Kind::constant ? n.b.value : value(n.b);
        switch (n.cmp) {
        case Compare::lt: return a < b;
        case Compare::le: return a <= b;
        case Compare::gt: return a > b;
        case Compare::ge: return a >= b;
        case Compare::eq: return a == b;
        case Compare::ne: return a != b;
        }
        return false;
    }

    friend class ConditionParser;
    std::vector<Node> nodes_;
    std::uint32_t root_ = 0;
    std::string text_;
};

} // namespace kestrel
