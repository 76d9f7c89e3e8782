// <table>: a value, or a gain on an <input>, scheduled on one to three signals (linear interpolation,
// clamped at the ends). Memoryless: looked up afresh at every evaluation.
#include "components/fcs/fcs_reader.h"

#include "xml/table_reader.h"

namespace kestrel {
namespace {

class Schedule final : public FcsComponent {
public:
    explicit Schedule(const FcsReader& r) : FcsComponent(r), table_(Table1D({0.0}, {0.0}))
    {
        Dimension values = r.dim();
        const char* values_unit = r.unit();
        if (r.node().child("input")) {
            in_ = r.input(false);
            values = r.dim() / r.ctx().info(*in_).dim;
            values_unit = nullptr; // a gain's values are SI: output per input
        }
        auto loaded = read_table(
            r.node(),
            [&](const XmlNode& axis, const std::string& of) {
                const SignalId id = r.signal(axis, of);
                axes_[count_++] = id;
                return r.ctx().info(id).dim;
            },
            values, values_unit);
        table_ = std::move(loaded.table);
        r.ctx().add_hints(count_);
    }
    void evaluate_signals(double* signals, const double* /*z*/, TableHint* hints) const override
    {
        const double* s = signals;
        double v = 0.0;
        if (const auto* t1 = std::get_if<Table1D>(&table_))
            v = (*t1)(s[axes_[0]], hints[0]);
        else if (const auto* t2 = std::get_if<Table2D>(&table_))
            v = (*t2)(s[axes_[0]], s[axes_[1]], hints[0], hints[1]);
        else
            v = std::get<Table3D>(table_)(s[axes_[0]], s[axes_[1]], s[axes_[2]], hints[0], hints[1], hints[2]);
        signals[out_] = in_ ? v * s[*in_] : v;
    }

private:
    std::optional<SignalId> in_;
    SignalId axes_[3] = {};
    std::uint32_t count_ = 0;
    std::variant<Table1D, Table2D, Table3D> table_;
};

} // namespace

void register_fcs_schedule(Registry& registry)
{
    add_fcs_kind<Schedule>(registry, "table",
                           "control system: a value or a gain on <input> scheduled on 1-3 signals (<breakpoints of>)");
}

} // namespace kestrel
