// The command line's argument reading, shared by the commands: options with their values (as
// "--name VALUE" or "--name=VALUE"), usage errors, and the tolerance options of kestrel compare.
#pragma once

#include "io/compare.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace kestrel {

// A mistake in the command line: the command prints it with its usage hint and exits 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};
// A file an option names that cannot be read (a tolerance file): exit 1, as for the files themselves.
struct OptionFileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Walks the arguments one by one. For "--name=VALUE", arg() is "--name" and value() is VALUE.
class ArgReader {
public:
    explicit ArgReader(const std::vector<std::string>& args) : args_(args) {}
    // Moves to the next argument; false after the last.
    bool next();
    const std::string& arg() const { return arg_; }
    // The whole argument as given, for messages.
    const std::string& given() const { return args_[i_]; }
    bool is_option() const { return arg_.size() > 1 && arg_[0] == '-'; }
    // The current option's value; throws UsageError when it has none.
    std::string value();
    // Throws UsageError when the current option was given a value (--strict=1).
    void no_value() const;

private:
    const std::vector<std::string>& args_;
    std::size_t i_ = 0;
    bool started_ = false;
    std::string arg_, value_;
    bool has_value_ = false;
};

// The options of kestrel compare that decide a comparison: --abs, --rel, --angle, --tolerances, --time,
// --rel-floor, --allow-partial. True when `r.arg()` is one of them (its value read into `options`).
bool read_compare_option(ArgReader& r, CompareOptions& options);

} // namespace kestrel
