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

// At most this many levels of parentheses and `not` in one condition. The parser descends once per
// level and evaluation once per level, so the bound keeps both off the end of the stack; a long chain
// of `and`/`or` adds no level.
inline constexpr int max_condition_depth = 100;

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
    // `all` and `any` hold a whole chain (operands_[first, first + count)), so that `a and b and c …`
    // is one level deep however long it is; `negate` holds its operand in `first`.
    struct Node {
        enum class Op : std::uint8_t { compare, all, any, negate } op = Op::compare;
        Compare cmp = Compare::lt;
        ValueRef a, b;
        std::uint32_t first = 0, count = 0;
    };

    template <class Read>
    bool eval(std::uint32_t i, const Read& value) const
    {
        const Node& n = nodes_[i];
        switch (n.op) {
        case Node::Op::all:
            for (std::uint32_t k = n.first; k < n.first + n.count; ++k)
                if (!eval(operands_[k], value))
                    return false;
            return true;
        case Node::Op::any:
            for (std::uint32_t k = n.first; k < n.first + n.count; ++k)
                if (eval(operands_[k], value))
                    return true;
            return false;
        case Node::Op::negate: return !eval(n.first, value);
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
    std::vector<std::uint32_t> operands_;
    std::uint32_t root_ = 0;
    std::string text_;
};

} // namespace kestrel
