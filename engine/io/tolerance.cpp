#include "io/tolerance.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace kestrel {

namespace {

[[noreturn]] void fail(const std::string& origin, const std::string& what)
{
    throw std::runtime_error(origin + ": error: " + what);
}

bool parse_tolerance_value(std::string_view text, double& value)
{
    if (!text.empty() && text.front() == '+')
        text.remove_prefix(1);
    if (text.empty() || text.front() == '-' || text.front() == '+')
        return false;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return ec == std::errc() && end == text.data() + text.size() && std::isfinite(value) && value >= 0.0;
}

std::vector<std::string_view> split_words(std::string_view line)
{
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r'))
            ++i;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r')
            ++i;
        if (i > start)
            words.push_back(line.substr(start, i - start));
    }
    return words;
}

} // namespace

bool glob_match(std::string_view pattern, std::string_view name)
{
    // Iterative matcher with single-star backtracking: linear in practice, no recursion.
    std::size_t p = 0, n = 0;
    std::size_t star = std::string_view::npos, star_n = 0;
    while (n < name.size()) {
        if (p < pattern.size() && pattern[p] == '*') {
            star = p++;
            star_n = n;
        } else if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == name[n])) {
            ++p;
            ++n;
        } else if (star != std::string_view::npos) {
            p = star + 1;
            n = ++star_n;
        } else {
            return false;
        }
    }
    while (p < pattern.size() && pattern[p] == '*')
        ++p;
    return p == pattern.size();
}

std::optional<ToleranceRule> parse_tolerance_line(std::string_view line, const std::string& origin)
{
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos)
        line = line.substr(0, hash);
    const std::vector<std::string_view> words = split_words(line);
    if (words.empty())
        return std::nullopt;

    ToleranceRule rule;
    rule.origin = origin;
    std::size_t i = 0;
    if (words[0] == "norm") {
        rule.norm = true;
        i = 1;
    }
    for (; i < words.size(); ++i) {
        const std::string_view word = words[i];
        const bool is_abs = word.substr(0, 4) == "abs=";
        const bool is_rel = word.substr(0, 4) == "rel=";
        if (is_abs || is_rel) {
            std::optional<double>& slot = is_abs ? rule.abs : rule.rel;
            const std::string key(word.substr(0, 3));
            if (slot)
                fail(origin, key + "= given twice");
            double value = 0.0;
            if (!parse_tolerance_value(word.substr(4), value))
                fail(origin, "bad " + key + " tolerance '" + std::string(word.substr(4)) +
                                 "': expected a finite number >= 0");
            slot = value;
        } else if (word == "angle") {
            rule.angle = true;
        } else if (word.find('=') != std::string_view::npos) {
            fail(origin, "unknown setting '" + std::string(word) + "' (expected abs=, rel= or angle)");
        } else if (rule.abs || rule.rel || rule.angle) {
            fail(origin, "column name '" + std::string(word) + "' after the tolerances");
        } else if (!rule.norm && !rule.patterns.empty()) {
            fail(origin, "more than one column glob '" + std::string(word) +
                             "' (start the line with 'norm' for an error norm over several columns)");
        } else {
            rule.patterns.emplace_back(word);
        }
    }
    if (rule.patterns.empty())
        fail(origin, rule.norm ? "norm rule names no column" : "rule names no column");
    if (!rule.abs && !rule.rel && !rule.angle)
        fail(origin, "rule for '" + rule.patterns[0] + "' gives no abs=, rel= or angle");
    return rule;
}

std::vector<ToleranceRule> read_tolerance_file(const std::string& path)
{
    std::ifstream in(path);
    if (!in)
        throw std::runtime_error(path + ": error: cannot open file");
    std::vector<ToleranceRule> rules;
    std::string line;
    for (std::size_t line_no = 1; std::getline(in, line); ++line_no)
        if (auto rule = parse_tolerance_line(line, path + ":" + std::to_string(line_no)))
            rules.push_back(std::move(*rule));
    return rules;
}

ToleranceRule parse_tolerance_option(const std::string& option, std::string_view argument)
{
    const std::size_t eq = argument.rfind('=');
    if (eq == std::string_view::npos || eq == 0)
        throw std::runtime_error(option + ": expected COLUMN=TOLERANCE, got '" + std::string(argument) + "'");
    double value = 0.0;
    if (!parse_tolerance_value(argument.substr(eq + 1), value))
        throw std::runtime_error(option + ": bad tolerance '" + std::string(argument.substr(eq + 1)) +
                                 "': expected a finite number >= 0");
    ToleranceRule rule;
    rule.patterns.emplace_back(argument.substr(0, eq));
    (option == "--rel" ? rule.rel : rule.abs) = value;
    rule.origin = option + " " + std::string(argument);
    return rule;
}

} // namespace kestrel
