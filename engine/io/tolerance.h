// Tolerance rules for `kestrel compare`: which columns must agree, and how closely.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kestrel {

// One rule. A plain rule applies to every column whose name matches `patterns[0]` (a glob).
// A norm rule (`norm = true`) compares the Euclidean norm of the per-sample differences of all the
// columns its patterns match, taken together (e.g. a 3-D position error), as one extra result.
struct ToleranceRule {
    std::vector<std::string> patterns;
    bool norm = false;
    std::optional<double> abs;  // pass when max abs error <= abs ...
    std::optional<double> rel;  // ... or max rel error <= rel (only the tolerances given count)
    bool angle = false;         // degrees: differences wrapped into [-180, 180), interpolation unwrapped
    std::string origin;         // where the rule came from, for messages: "FILE:LINE" or "--abs"
};

// Glob match of the whole of `name`: '*' matches any run of characters (also empty), '?' one character.
bool glob_match(std::string_view pattern, std::string_view name);

// Parses one tolerance-file line (comment and blank lines give nothing). Grammar, tokens separated
// by spaces or tabs, '#' to the end of the line is a comment:
//     GLOB [abs=TOL] [rel=TOL] [angle]
//     norm COL_OR_GLOB... [abs=TOL] [rel=TOL] [angle]
// A rule needs at least one of abs=, rel=, angle. TOL is a finite number >= 0.
// Throws std::runtime_error "ORIGIN: error: ..." where ORIGIN is e.g. "tol.txt:3".
std::optional<ToleranceRule> parse_tolerance_line(std::string_view line, const std::string& origin);

// Reads a tolerance file; errors are "PATH:LINE: error: ..." (or "PATH: error: cannot open file").
std::vector<ToleranceRule> read_tolerance_file(const std::string& path);

// Parses the argument of --abs / --rel: "GLOB=TOL" (the last '=' separates). `option` is "--abs" or
// "--rel" and decides which tolerance is set. Throws std::runtime_error on a malformed argument.
ToleranceRule parse_tolerance_option(const std::string& option, std::string_view argument);

} // namespace kestrel
