#include "cli_args.h"

#include "io/tolerance.h"

#include <charconv>
#include <cmath>

namespace kestrel {

bool ArgReader::next()
{
    if (started_)
        ++i_;
    started_ = true;
    if (i_ >= args_.size())
        return false;
    arg_ = args_[i_];
    has_value_ = false;
    // --abs=COL=TOL splits at the first '='.
    if (arg_.rfind("--", 0) == 0)
        if (const std::size_t eq = arg_.find('='); eq != std::string::npos) {
            value_ = arg_.substr(eq + 1);
            arg_.resize(eq);
            has_value_ = true;
        }
    return true;
}

std::string ArgReader::value()
{
    if (has_value_)
        return value_;
    if (i_ + 1 >= args_.size())
        throw UsageError(arg_ + " needs a value");
    return args_[++i_];
}

void ArgReader::no_value() const
{
    if (has_value_)
        throw UsageError(arg_ + " takes no value");
}

bool read_compare_option(ArgReader& r, CompareOptions& options)
{
    const std::string& arg = r.arg();
    if (arg == "--abs" || arg == "--rel") {
        const std::string v = r.value();
        try {
            options.rules.push_back(parse_tolerance_option(arg, v));
        } catch (const std::runtime_error& e) {
            throw UsageError(e.what());
        }
    } else if (arg == "--angle") {
        ToleranceRule rule;
        rule.patterns.push_back(r.value());
        rule.angle = true;
        rule.origin = "--angle " + rule.patterns.back();
        options.rules.push_back(std::move(rule));
    } else if (arg == "--tolerances") {
        try {
            for (auto& rule : read_tolerance_file(r.value()))
                options.rules.push_back(std::move(rule));
        } catch (const UsageError&) {
            throw;
        } catch (const std::runtime_error& e) {
            throw OptionFileError(e.what());
        }
    } else if (arg == "--time") {
        options.time_column = r.value();
        if (options.time_column.empty())
            throw UsageError("--time needs a column name");
    } else if (arg == "--rel-floor") {
        const std::string v = r.value();
        double x = 0.0;
        const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
        if (ec != std::errc() || end != v.data() + v.size() || !(x >= 0.0) || !std::isfinite(x))
            throw UsageError("--rel-floor: expected a finite number >= 0, got '" + v + "'");
        options.rel_floor = x;
    } else if (arg == "--allow-partial") {
        r.no_value();
        options.allow_partial = true;
    } else {
        return false;
    }
    return true;
}

} // namespace kestrel
