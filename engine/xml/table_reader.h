// Reads a <table> element: one to three <breakpoints of="…"> axes and a <values> block, whose lines
// are the rows of the last axis (so a ragged table is caught with the line it is on).
#pragma once

#include "math/table.h"
#include "xml/document.h"

#include <cstddef>
#include <functional>
#include <string>
#include <variant>
#include <vector>

namespace kestrel {

struct TableAxisSpec {
    std::string of; // what the axis is a function of, as written
    int line = 0;
};

struct LoadedTable {
    std::vector<TableAxisSpec> axes;
    std::variant<Table1D, Table2D, Table3D> table;
};

// At most this many values in one table (2^24, 128 MiB as doubles): the declared size is checked
// before anything is reserved for it, so a small file cannot ask for gigabytes.
inline constexpr std::size_t max_table_values = std::size_t{1} << 24;

// `axis_dimension` tells the dimension of the quantity an axis is "of" (it fails at the node for an
// unknown one); `value_dimension` is that of the values.
LoadedTable read_table(const XmlNode& table,
                       const std::function<Dimension(const XmlNode& axis, const std::string& of)>& axis_dimension,
                       const Dimension& value_dimension, const char* value_default_unit = nullptr);

} // namespace kestrel
