#include "components/fcs/fcs_reader.h"

#include <tinyxml2.h>

#include <array>
#include <sstream>
#include <string_view>

namespace kestrel {
namespace {

constexpr std::array<std::string_view, 18> fcs_kinds = {
    "gain",     "sum",          "product",  "table",  "lag",      "lead_lag",   "washout",  "second_order",
    "integrator", "pid",        "limiter",  "rate_limiter", "deadband", "switch", "selector", "unit_delay",
    "actuator", "sensor"};

bool is_fcs_kind(std::string_view kind)
{
    for (auto k : fcs_kinds)
        if (k == kind)
            return true;
    return false;
}

// "2.5 rad", or "2.5" for a dimensionless value.
std::string number_text(double v, const Dimension& d = dim::none)
{
    std::ostringstream s;
    s.precision(6);
    s << v;
    if (!(d == dim::none))
        s << ' ' << si_unit_name(d);
    return s.str();
}

// Only on the error path: looks through the components after `node` for one whose output is `signal`,
// so that the message can say it is declared below instead of merely unknown. Returns its description.
std::optional<std::string> declared_below(const XmlNode& node, const std::string& signal)
{
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(node.document_path().string().c_str()) != tinyxml2::XML_SUCCESS)
        return std::nullopt;
    const auto* root = doc.RootElement();
    const auto* components = root ? root->FirstChildElement("components") : nullptr;
    if (!components)
        return std::nullopt;
    const auto own_name = node.attribute("name");
    bool after = false;
    for (const auto* e = components->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const char* name = e->Attribute("name");
        if (!after) {
            after = e->GetLineNum() == node.line() && node.name() == e->Name() &&
                    (own_name ? name && *own_name == name : !name);
            continue;
        }
        std::string out;
        if (const char* o = e->Attribute("output"))
            out = o;
        else if (is_fcs_kind(e->Name()))
            out = "fcs/" + std::string(name ? name : e->Name());
        if (out == signal)
            return "<" + std::string(e->Name()) + (name ? " name=\"" + std::string(name) + "\"" : "") + "> on line " +
                   std::to_string(e->GetLineNum());
    }
    return std::nullopt;
}

} // namespace

FcsReader::FcsReader(const XmlNode& node, BuildContext& ctx) : node_(node), ctx_(ctx), kind_(node.name())
{
    name_ = node.attribute("name").value_or(kind_);
    output_name_ = node.attribute("output").value_or("fcs/" + name_);
    unit_ = node.attribute("unit").value_or("");
    std::string why;
    const auto u = parse_unit(unit_, &why);
    if (!u)
        node.fail("attribute 'unit': " + why);
    if (u->offset != 0.0)
        node.fail("unit '" + unit_ + "' has an offset; a control signal's biases and widths are differences, use K");
    dim_ = u->dim;
    rate_unit_ = unit_.empty() ? "1/s" : unit_ + "/s";
    sampled_ = node.choice_attribute("sampling", {"stage", "step"}, "stage") == "step";
    output_ = ctx.add_output(node, output_name_, dim_, "output of the <" + kind_ + "> '" + name_ + "'");
}

SignalId FcsReader::signal(const XmlNode& where, const std::string& name) const
{
    if (name.empty())
        where.fail("expected the name of a signal");
    if (name == output_name_)
        where.fail("<" + kind_ + " name=\"" + name_ + "\"> reads its own output '" + name +
                   "': an algebraic loop; put a <unit_delay> (or a filter with state) in the loop");
    if (!ctx_.existing(name)) {
        if (auto below = declared_below(node_, name))
            where.fail("signal '" + name + "' is the output of " + *below +
                       ", which is declared below this component; components run in the order they are declared,"
                       " so move that one above this one (or break the loop with a <unit_delay>)");
    }
    return ctx_.read_signal(where, name);
}

void FcsReader::require_dimension(const XmlNode& where, SignalId id, const Dimension& expected, const char* why,
                                  bool is_output) const
{
    const Dimension& d = ctx_.info(id).dim;
    if (d == expected)
        return;
    std::string text = "signal '" + ctx_.info(id).name + "' has the dimension " + describe(d) + " [" +
                       si_unit_name(d) + "] but " + why + " " + describe(expected) + " [" + si_unit_name(expected) + "]";
    if (is_output)
        text += "; set unit=\"…\" on the <" + kind_ + "> to a unit of " + describe(d) +
                ", or scale the signal with a <gain> first";
    where.fail(text);
}

SignalId FcsReader::input(bool same_dimension) const
{
    const XmlNode in = node_.required_child("input");
    const SignalId id = signal(in);
    if (same_dimension)
        require_dimension(in, id, dim_, "this component's output is", true);
    return id;
}

std::optional<SignalId> FcsReader::optional_signal(const char* child) const
{
    if (auto c = node_.child(child))
        return signal(*c);
    return std::nullopt;
}

std::vector<XmlNode> FcsReader::inputs(std::size_t min_count) const
{
    auto list = node_.children("input");
    if (list.empty())
        node_.fail("missing required element <input>");
    if (list.size() < min_count)
        node_.fail("a <" + kind_ + "> needs at least " + std::to_string(min_count) + " <input> elements, got " +
                   std::to_string(list.size()));
    return list;
}

Operand FcsReader::operand(const XmlNode& where) const
{
    Operand op;
    const std::string text = where.text();
    if (parse_number(text)) {
        op.constant = where.quantity(dim_, unit());
        return op;
    }
    op.is_signal = true;
    op.id = signal(where, text);
    require_dimension(where, op.id, dim_, "this component's output is", true);
    return op;
}

double FcsReader::time_constant(const char* child) const
{
    const XmlNode c = node_.required_child(child);
    const double tau = c.quantity(dim::time, "s");
    if (!(tau > 0.0))
        c.fail("<" + std::string(child) + "> must be positive, got " + number_text(tau, dim::time));
    return tau;
}

std::optional<double> FcsReader::optional_time_constant(const char* child) const
{
    if (!node_.child(child))
        return std::nullopt;
    return time_constant(child);
}

double FcsReader::number(const char* child, double fallback) const
{
    return node_.optional_child_quantity(child, dim::none).value_or(fallback);
}

OutputLimits FcsReader::limits() const
{
    OutputLimits l;
    if (auto lo = node_.optional_child_quantity("min", dim_, unit()))
        l.lo = *lo;
    if (auto hi = node_.optional_child_quantity("max", dim_, unit()))
        l.hi = *hi;
    if (!(l.lo < l.hi))
        node_.fail("<min> (" + number_text(l.lo, dim_) + ") must be less than <max> (" + number_text(l.hi, dim_) + ")");
    return l;
}

Start FcsReader::start(Start fallback) const
{
    const char* f = fallback == Start::zero ? "zero" : "input";
    return node_.choice_attribute("start", {"zero", "input"}, f) == "zero" ? Start::zero : Start::input;
}

} // namespace kestrel
