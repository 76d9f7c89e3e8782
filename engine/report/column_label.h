// A CSV column's name and unit, read from its header, and finding a column by what a user typed.
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace kestrel {

struct ColumnLabel {
    std::string name;  // the header without its unit
    std::string unit;  // empty when the header carries none
};

// The engine's header form "NAME [UNIT]" gives UNIT as written. Otherwise a NASA-style suffix
// "name_UNIT" is accepted when the underscore-separated tail, read with '/' for '_', parses as a
// dimensioned unit of xml/units.h ("altitudeMsl_ft" is ft, "localGravity_ft_s2" is ft/s2); one
// trailing component word is skipped ("eiVelocity_ft_s_X" is ft/s, "eulerAngle_deg_Yaw" is deg).
// Anything else has no unit.
ColumnLabel column_label(std::string_view header);

// The axis title of a column: "NAME [UNIT]", or NAME without a unit.
std::string axis_title(std::string_view header);

// The column of `header` that `wanted` names: its exact text, else the one column whose name
// (column_label) is `wanted`. nullopt when none does, or when several names match.
std::optional<std::size_t> find_column(const std::vector<std::string>& header, std::string_view wanted);

// "a, b, c": the columns, for an error that lists those that do exist.
std::string list_columns(const std::vector<std::string>& header);

// Splits "a,b,c" at commas; empty items are dropped.
std::vector<std::string> split_list(std::string_view text);

} // namespace kestrel

namespace kestrel {

// A column an option names that a file does not have (a usage error: the command line is wrong for
// the file). The message names the option and the file and lists the columns it does have.
struct ColumnError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The index of `wanted` (find_column) in `header`, or a ColumnError
// "OPTION: FILE has no column 'wanted'; its columns: a, b, c".
std::size_t require_column(const std::vector<std::string>& header, std::string_view wanted, const std::string& option,
                           const std::string& file);

} // namespace kestrel
