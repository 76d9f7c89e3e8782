#include "batch/batch_spec.h"

#include "io/number_format.h"
#include "xml/document.h"

#include <tinyxml2.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <set>

namespace kestrel {
namespace {

// The most flights one batch may make: a summary row each, and the plan holds them all.
constexpr std::uint64_t max_flights = 10'000'000;

double number_attribute(const XmlNode& n, const char* name)
{
    const std::string text = n.required_attribute(name);
    const auto v = parse_number(text);
    if (!v)
        n.fail("attribute '" + std::string(name) + "' = '" + text + "' must be a finite number (in the parameter's unit)");
    return *v;
}

std::optional<double> optional_number(const XmlNode& n, const char* name)
{
    if (!n.attribute(name))
        return std::nullopt;
    return number_attribute(n, name);
}

std::uint64_t whole_attribute(const XmlNode& n, const char* name, std::uint64_t lo, std::uint64_t hi)
{
    const std::string text = n.required_attribute(name);
    std::uint64_t v = 0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size() || v < lo || v > hi)
        n.fail("attribute '" + std::string(name) + "' = '" + text + "' must be a whole number from " +
               std::to_string(lo) + " to " + std::to_string(hi));
    return v;
}

std::vector<std::string> sweep_values(const XmlNode& p)
{
    std::vector<std::string> values;
    if (const auto list = p.attribute("values")) {
        if (p.attribute("from") || p.attribute("to") || p.attribute("step"))
            p.fail("give either values=\"…\" or from, to and step, not both");
        std::string token;
        for (std::size_t i = 0; i <= list->size(); ++i) {
            const char c = i < list->size() ? (*list)[i] : ' ';
            if (c == ' ' || c == ',' || c == '\t' || c == '\n' || c == '\r') {
                if (token.empty())
                    continue;
                if (!parse_number(token))
                    p.fail("value '" + token + "' is not a finite number (the unit is the parameter's unit attribute)");
                values.push_back(token);
                token.clear();
            } else {
                token.push_back(c);
            }
        }
        if (values.empty())
            p.fail("an empty sweep: values=\"\" gives no flight");
        return values;
    }
    const double from = number_attribute(p, "from");
    const double to = number_attribute(p, "to");
    const double step = number_attribute(p, "step");
    if (!(step > 0.0))
        p.fail("step must be positive");
    if (to < from)
        p.fail("an empty sweep: to (" + format_double(to) + ") is below from (" + format_double(from) + ")");
    const double n = std::floor((to - from) / step * (1.0 + 1e-12) + 1e-9);
    if (n + 1.0 > static_cast<double>(max_flights))
        p.fail("the sweep has more than " + std::to_string(max_flights) + " values");
    for (double k = 0.0; k <= n; k += 1.0)
        values.push_back(format_double(from + k * step));
    return values;
}

Distribution read_distribution(const XmlNode& p)
{
    Distribution d;
    const std::string kind = p.choice_attribute("distribution", {"normal", "uniform"}, nullptr);
    if (kind == "uniform") {
        d.kind = Distribution::Kind::uniform;
        d.min = number_attribute(p, "min");
        d.max = number_attribute(p, "max");
        if (!(d.max > d.min))
            p.fail("a uniform distribution needs min < max");
        return d;
    }
    d.mean = number_attribute(p, "mean");
    d.deviation = number_attribute(p, "deviation");
    if (d.deviation < 0.0)
        p.fail("the deviation must not be negative, got " + p.required_attribute("deviation"));
    d.min = optional_number(p, "min").value_or(-std::numeric_limits<double>::max());
    d.max = optional_number(p, "max").value_or(std::numeric_limits<double>::max());
    if (!(d.max > d.min))
        p.fail("a truncated normal needs min < max");
    if (distribution_mass(d) < 1e-3)
        p.fail("the interval [min, max] holds less than 0.1 % of the normal distribution: draws would be rejected "
               "almost always; widen it or move the mean");
    return d;
}

BatchParameter read_parameter(const XmlNode& p, BatchGroup::Kind kind)
{
    BatchParameter b;
    b.name = p.required_attribute("name");
    if (b.name.empty() || b.name.find_first_of(",\"\r\n") != std::string::npos)
        p.fail("a parameter's name must be non-empty, without a comma, a quote or a line break");
    b.unit = p.attribute("unit").value_or("");
    if (!b.unit.empty()) {
        std::string why;
        if (!parse_unit(b.unit, &why))
            p.fail("unit '" + b.unit + "': " + why);
    }
    b.edit.path = p.required_attribute("path");
    b.edit.unit = b.unit;
    b.edit.origin_file = p.file();
    b.edit.origin_line = p.line();
    b.edit.origin_element = p.path();
    const std::string root = b.edit.path.substr(0, b.edit.path.find_first_of("/@#["));
    if (root != "script" && root != "aircraft")
        p.fail("path '" + b.edit.path + "' must start with script/ (the script) or aircraft/ (its aircraft)");
    b.aircraft = root == "aircraft";
    if (kind == BatchGroup::Kind::sweep)
        b.values = sweep_values(p);
    else
        b.distribution = read_distribution(p);
    return b;
}

BatchGroup read_group(const XmlNode& g, const std::filesystem::path& dir)
{
    BatchGroup group;
    const std::string_view tag = g.name();
    group.kind = tag == "flight" ? BatchGroup::Kind::flight
               : tag == "sweep"  ? BatchGroup::Kind::sweep
                                 : BatchGroup::Kind::dispersion;
    group.script_text = g.required_attribute("script");
    group.script = dir / group.script_text;
    group.origin_file = g.file();
    group.origin_line = g.line();
    if (group.kind == BatchGroup::Kind::flight) {
        group.reference = g.attribute("reference").value_or("");
        return group;
    }
    if (group.kind == BatchGroup::Kind::dispersion) {
        group.flights = whole_attribute(g, "flights", 1, max_flights);
        group.seed = whole_attribute(g, "seed", 0, (1ull << 53));
    }
    std::set<std::string> names;
    for (const auto& p : g.children("parameter")) {
        group.parameters.push_back(read_parameter(p, group.kind));
        if (!names.insert(group.parameters.back().name).second)
            p.fail("a second parameter named '" + group.parameters.back().name + "'");
    }
    if (group.parameters.empty())
        g.fail("an empty " + std::string(tag) + ": it needs at least one <parameter>");
    if (group.count() > max_flights)
        g.fail("the grid has " + std::to_string(group.count()) + " flights, more than " + std::to_string(max_flights));
    return group;
}

SummaryValue read_value(const XmlNode& v)
{
    SummaryValue s;
    const std::string_view tag = v.name();
    s.kind = tag == "end" ? SummaryValue::Kind::end : tag == "min" ? SummaryValue::Kind::min : SummaryValue::Kind::max;
    s.signal = v.required_attribute("signal");
    s.unit = v.attribute("unit").value_or("");
    if (!s.unit.empty()) {
        std::string why;
        const auto u = parse_unit(s.unit, &why);
        if (!u)
            v.fail("unit '" + s.unit + "': " + why);
        s.to = *u;
    }
    const std::string name = v.attribute("header").value_or(s.signal);
    s.header = std::string(tag) + " " + name + (s.unit.empty() ? "" : " [" + s.unit + "]");
    if (s.header.find_first_of(",\"\r\n") != std::string::npos)
        v.fail("header '" + s.header + "' may not contain a comma, a quote or a line break");
    s.origin_file = v.file();
    s.origin_line = v.line();
    s.origin_element = v.path();
    return s;
}

} // namespace

std::uint64_t BatchGroup::count() const
{
    if (kind == Kind::flight)
        return 1;
    if (kind == Kind::dispersion)
        return flights;
    std::uint64_t n = 1;
    for (const auto& p : parameters)
        n = p.values.size() > max_flights / std::max<std::uint64_t>(n, 1) ? max_flights + 1 : n * p.values.size();
    return n;
}

std::uint64_t BatchSpec::count() const
{
    std::uint64_t n = 0;
    for (const auto& g : groups)
        n += g.count();
    return n;
}

std::vector<std::string> BatchSpec::parameter_columns() const
{
    std::vector<std::string> columns;
    for (const auto& g : groups)
        for (const auto& p : g.parameters) {
            const std::string c = p.name + (p.unit.empty() ? "" : " [" + p.unit + "]");
            if (std::find(columns.begin(), columns.end(), c) == columns.end())
                columns.push_back(c);
        }
    return columns;
}

BatchSpec read_batch(const std::filesystem::path& path)
{
    XmlDocument doc(path);
    XmlNode root = doc.root("batch");
    BatchSpec spec;
    spec.file = path;
    spec.name = root.attribute("name").value_or(path.stem().string());
    if (auto d = root.child("description"))
        d->accept_subtree();
    const auto dir = path.parent_path();
    for (const auto& node : root.all_children()) {
        const std::string_view tag = node.name();
        if (tag == "flight" || tag == "sweep" || tag == "dispersion") {
            spec.groups.push_back(read_group(node, dir));
        } else if (tag == "summary") {
            for (const auto& v : node.all_children()) {
                if (v.name() != "end" && v.name() != "min" && v.name() != "max")
                    v.fail("unknown element; a <summary> holds <end>, <min> and <max>");
                spec.values.push_back(read_value(v));
                for (std::size_t i = 0; i + 1 < spec.values.size(); ++i)
                    if (spec.values[i].header == spec.values.back().header)
                        v.fail("a second summary column '" + spec.values.back().header + "'");
            }
        } else if (tag == "compare") {
            if (spec.compare)
                node.fail("<compare> may appear only once");
            BatchCompare c;
            c.output = node.required_attribute("output");
            c.reference = node.required_attribute("reference");
            const std::string tol = node.required_attribute("tolerances");
            try {
                c.rules = read_tolerance_file((dir / tol).string());
            } catch (const std::runtime_error& e) {
                node.fail(std::string("tolerances: ") + e.what());
            }
            if (c.rules.empty())
                node.fail("the tolerance file '" + tol + "' holds no rule: every comparison would pass");
            c.origin_file = node.file();
            c.origin_line = node.line();
            spec.compare = std::move(c);
        } else if (tag != "description") {
            node.fail("unknown element; a <batch> holds <flight>, <sweep>, <dispersion>, <summary>, <compare>");
        }
    }
    if (spec.groups.empty())
        root.fail("an empty batch: it needs a <flight>, a <sweep> or a <dispersion>");
    if (spec.count() > max_flights)
        root.fail("the batch has more than " + std::to_string(max_flights) + " flights");
    for (const auto& g : spec.groups)
        if (!g.reference.empty() && !spec.compare)
            root.fail("a <flight reference=\"…\"> needs a <compare> (its output and tolerances)");
    doc.check_all_used();
    return spec;
}

BatchSpec batch_of_scripts(const std::vector<std::filesystem::path>& scripts)
{
    BatchSpec spec;
    spec.name = "scripts";
    for (const auto& s : scripts) {
        BatchGroup g;
        g.script = s;
        g.script_text = s.string();
        g.origin_file = s.string();
        spec.groups.push_back(std::move(g));
    }
    return spec;
}

std::string root_element(const std::filesystem::path& path)
{
    tinyxml2::XMLDocument doc;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec) || std::filesystem::file_size(path, ec) > max_xml_file_bytes)
        return "";
    if (doc.LoadFile(path.string().c_str()) != tinyxml2::XML_SUCCESS || !doc.RootElement())
        return "";
    return doc.RootElement()->Name();
}

} // namespace kestrel
