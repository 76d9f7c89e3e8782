// Switching: <switch> picks one of two values by a signal compared with a constant; <selector> picks one
// of several by an index signal. Both are memoryless (the choice is made afresh at every evaluation).
#include "components/fcs/fcs_reader.h"

#include <cmath>

namespace kestrel {
namespace {

enum class Test : std::uint8_t { gt, ge, lt, le, eq, ne };

class Switch final : public FcsComponent {
public:
    explicit Switch(const FcsReader& r) : FcsComponent(r)
    {
        const XmlNode c = r.node().required_child("condition");
        const std::string name = c.required_attribute("signal");
        cond_ = r.signal(c, name);
        const std::string t = c.choice_attribute("test", {"gt", "ge", "lt", "le", "eq", "ne"}, nullptr);
        const Test tests[] = {Test::gt, Test::ge, Test::lt, Test::le, Test::eq, Test::ne};
        const char* names[] = {"gt", "ge", "lt", "le", "eq", "ne"};
        for (int i = 0; i < 6; ++i)
            if (t == names[i])
                test_ = tests[i];
        const Dimension& d = r.ctx().info(cond_).dim;
        value_ = c.attribute_quantity("value", d, d == dim::angle ? "rad" : nullptr);
        then_ = r.operand(r.node().required_child("then"));
        else_ = r.operand(r.node().required_child("else"));
    }
    void evaluate_signals(double* signals, const double* /*z*/, TableHint* /*hints*/) const override
    {
        const double s = signals[cond_];
        bool pass = false;
        switch (test_) {
        case Test::gt: pass = s > value_; break;
        case Test::ge: pass = s >= value_; break;
        case Test::lt: pass = s < value_; break;
        case Test::le: pass = s <= value_; break;
        case Test::eq: pass = s == value_; break;
        case Test::ne: pass = s != value_; break;
        }
        signals[out_] = (pass ? then_ : else_).value(signals);
    }

private:
    SignalId cond_ = 0;
    Test test_ = Test::gt;
    double value_ = 0.0;
    Operand then_, else_;
};

// Case i = round(index), clamped to the cases there are (a NaN index picks the first).
class Selector final : public FcsComponent {
public:
    explicit Selector(const FcsReader& r) : FcsComponent(r)
    {
        const XmlNode index = r.node().required_child("index");
        index_ = r.signal(index);
        r.require_dimension(index, index_, dim::none, "an <index> must be");
        for (const auto& c : r.node().children("case"))
            cases_.push_back(r.operand(c));
        if (cases_.size() < 2)
            r.node().fail("a <selector> needs at least two <case> elements, got " + std::to_string(cases_.size()));
    }
    void evaluate_signals(double* signals, const double* /*z*/, TableHint* /*hints*/) const override
    {
        const double i = std::round(signals[index_]);
        const double last = static_cast<double>(cases_.size() - 1);
        const std::size_t k = i >= 0.0 ? static_cast<std::size_t>(i < last ? i : last) : 0;
        signals[out_] = cases_[k].value(signals);
    }

private:
    SignalId index_ = 0;
    std::vector<Operand> cases_;
};

} // namespace

void register_fcs_switching(Registry& registry)
{
    add_fcs_kind<Switch>(registry, "switch", "control system: <then> when a signal passes a test against a constant, else <else>");
    add_fcs_kind<Selector>(registry, "selector", "control system: the <case> picked by round(<index>)");
}

} // namespace kestrel
