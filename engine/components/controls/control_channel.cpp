#include "components/controls/control_channel.h"

#include "xml/table_reader.h"

namespace kestrel {
namespace {

class ControlChannel final : public SignalMap {
public:
    ControlChannel(const XmlNode& node, BuildContext& ctx)
        : SignalMap("control_channel", node.attribute("name").value_or("control_channel")),
          map_({0.0}, {0.0})
    {
        const std::string input_name = node.required_attribute("input");
        input_ = ctx.read_signal(node, input_name);
        const Dimension input_dim = ctx.info(input_).dim;

        const std::string output_name = node.required_attribute("output");
        if (const SignalInfo* taken = ctx.existing(output_name)) {
            const bool is_input = taken->access == SignalAccess::input;
            node.fail("output '" + output_name + "' clashes with an existing signal (" +
                      (is_input ? "an input from <inputs>" : "a core signal or another component's output") +
                      "); give the channel an output name of its own");
        }
        const std::string unit_text = node.attribute("unit").value_or("");
        std::string why;
        const auto unit = parse_unit(unit_text, &why);
        if (!unit)
            node.fail(why);

        const auto table = node.required_child("table");
        if (table.children("breakpoints").size() != 1)
            table.fail("a control_channel's table has exactly one <breakpoints of=\"input\"> axis");
        auto loaded = read_table(
            table,
            [&](const XmlNode& axis, const std::string& of) {
                if (of != "input" && of != input_name)
                    axis.fail("unknown table axis '" + of + "': a control_channel maps its input, write of=\"input\"");
                return input_dim;
            },
            unit->dim, unit_text.empty() ? nullptr : unit_text.c_str());
        map_ = std::get<Table1D>(std::move(loaded.table));
        ctx.add_hints(1);
        output_ = ctx.add_output(node, output_name, unit->dim, "control channel '" + name() + "': " + input_name +
                                                                    " mapped by its table (clamped at the ends)");
    }

    void evaluate_signals(double* signals, const double*, TableHint* hints) const override
    {
        signals[output_] = map_(signals[input_], hints[0]);
    }

private:
    Table1D map_;
    SignalId input_ = 0, output_ = 0;
};

} // namespace

void register_control_channels(Registry& registry)
{
    registry.add(
        "control_channel",
        [](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
            return std::make_unique<ControlChannel>(node, ctx);
        },
        "maps a normalized pilot input to a deflection or command signal through a 1-D table, clamped");
}

} // namespace kestrel
