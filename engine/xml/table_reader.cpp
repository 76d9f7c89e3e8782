#include "xml/table_reader.h"

#include "xml/number_list.h"

#include <stdexcept>

namespace kestrel {
namespace {

// Splits the values text into non-empty lines, each with the line number it has in the file.
std::vector<std::pair<int, std::string>> value_lines(const XmlNode& values)
{
    std::vector<std::pair<int, std::string>> lines;
    const std::string text = values.raw_text();
    int line = values.line();
    std::size_t start = 0;
    while (start <= text.size()) {
        auto end = text.find('\n', start);
        if (end == std::string::npos)
            end = text.size();
        const std::string row = text.substr(start, end - start);
        if (row.find_first_not_of(" \t\r") != std::string::npos)
            lines.emplace_back(line, row);
        ++line;
        start = end + 1;
    }
    return lines;
}

} // namespace

LoadedTable read_table(const XmlNode& table,
                       const std::function<Dimension(const XmlNode& axis, const std::string& of)>& axis_dimension,
                       const Dimension& value_dimension, const char* value_default_unit)
{
    const auto axis_nodes = table.children("breakpoints");
    if (axis_nodes.empty())
        table.fail("a <table> needs at least one <breakpoints of=\"…\"> element");
    if (axis_nodes.size() > 3)
        table.fail("a <table> has at most three <breakpoints> axes, got " + std::to_string(axis_nodes.size()));

    std::vector<TableAxisSpec> axes;
    std::vector<std::vector<double>> points;
    for (const auto& node : axis_nodes) {
        const std::string of = node.required_attribute("of");
        const Dimension d = axis_dimension(node, of);
        auto p = node.quantities(d, d == dim::angle ? "rad" : nullptr);
        if (p.empty())
            node.fail("empty <breakpoints>: expected at least one number");
        try {
            // Table1D checks order and finiteness and names the offending index.
            Table1D check(p, std::vector<double>(p.size(), 0.0));
        } catch (const std::invalid_argument& e) {
            node.fail(e.what());
        }
        axes.push_back({of, node.line()});
        points.push_back(std::move(p));
    }

    // Before the values are split or reserved: a few hundred kilobytes of breakpoints can declare
    // billions of values (and a reserve that large is a std::bad_alloc, not a LoadError).
    std::size_t declared = 1;
    std::string shape;
    for (const auto& p : points)
        shape += (shape.empty() ? "" : " x ") + std::to_string(p.size());
    for (const auto& p : points) {
        if (p.size() > max_table_values / declared)
            table.fail("a table of " + shape + " breakpoints has more values than the limit of " +
                       std::to_string(max_table_values) + " per table");
        declared *= p.size();
    }

    const XmlNode values = table.required_child("values");
    const Unit u = values.unit(value_dimension, value_default_unit);
    const std::size_t columns = points.back().size();
    std::size_t rows = 1;
    for (std::size_t i = 0; i + 1 < points.size(); ++i)
        rows *= points[i].size();

    auto lines = value_lines(values);
    // A 1-D table has one row; it may be written over several lines.
    if (points.size() == 1 && lines.size() > 1) {
        std::string joined;
        for (const auto& l : lines)
            joined += l.second + "\n";
        lines = {{lines.front().first, joined}};
    }
    if (lines.empty())
        values.fail("empty table: expected " + std::to_string(rows * columns) + " values");
    if (lines.size() != rows)
        values.fail("expected " + std::to_string(rows) + " rows of values (one per breakpoint" +
                    std::string(points.size() == 3 ? " pair of the first two axes" : " of the first axis") + "), got " +
                    std::to_string(lines.size()));
    std::vector<double> data;
    data.reserve(rows * columns);
    ListSeparator separator = ListSeparator::unknown;
    for (const auto& entry : lines) {
        // Not a structured binding: C++20 lets a lambda capture one, clang 14 (the fuzz build) does not.
        const int line = entry.first;
        const auto& row = entry.second;
        std::size_t count = 0;
        const auto e = split_number_list(row, separator, [&](std::string_view word, int at) {
            const auto v = parse_number(word);
            if (!v)
                throw LoadError(values.file(), line + at, values.path(), "'" + std::string(word) + "' is not a number");
            data.push_back(values.si_value(*v, u, word, value_default_unit, line + at));
            ++count;
        });
        if (e)
            throw LoadError(values.file(), line + e->line, values.path(), e->message);
        if (count != columns)
            throw LoadError(values.file(), line, values.path(),
                            "ragged table: this row has " + std::to_string(count) + " values, expected " +
                                std::to_string(columns) + " (one per breakpoint of '" + axes.back().of + "')");
    }

    LoadedTable out{axes, Table1D({0.0}, {0.0})};
    try {
        if (points.size() == 1)
            out.table = Table1D(points[0], data);
        else if (points.size() == 2)
            out.table = Table2D(points[0], points[1], data);
        else
            out.table = Table3D(points[0], points[1], points[2], data);
    } catch (const std::invalid_argument& e) {
        values.fail(e.what());
    }
    return out;
}

} // namespace kestrel
