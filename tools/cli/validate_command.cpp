// kestrel validate FILE…: loads aircraft and scripts without flying them and lists every error.
#include "commands.h"

#include "components/registry.h"
#include "check/validate.h"

#include <iostream>

namespace {

const char* const usage_line = "usage: kestrel validate FILE...\n";

void usage(std::ostream& out)
{
    out << usage_line
        << "\n"
           "Loads each FILE without flying it: an aircraft, a script with the aircraft it names, or a batch\n"
           "with its scripts (the\n"
           "root element tells which: "
        << kestrel::known_file_kinds()
        << ").\n"
           "Prints every error found, in file order, as FILE:LINE: error: <element>: message, then one\n"
           "line per FILE: 'FILE: ok' or 'FILE: N errors'. After an error in one element it goes on with\n"
           "the next. An error that follows from an earlier one is not listed but counted as a skipped\n"
           "check (schemas/README.md, \"Validating files\").\n"
           "\n"
           "Exits 0 when every FILE is valid, 1 when any has an error, 2 for a usage error.\n";
}

std::string plural(std::size_t n, const char* noun)
{
    return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

} // namespace

int command_validate(const std::vector<std::string>& args)
{
    std::vector<std::string> files;
    for (const std::string& a : args) {
        if (a == "--help" || a == "-h") {
            usage(std::cout);
            return 0;
        }
        if (a.size() > 1 && a[0] == '-') {
            std::cerr << "kestrel validate: unknown option '" << a << "'\n" << usage_line;
            return 2;
        }
        files.push_back(a);
    }
    if (files.empty()) {
        std::cerr << usage_line;
        return 2;
    }
    kestrel::Registry registry;
    kestrel::register_builtin_components(registry);
    bool any_error = false;
    for (const std::string& file : files) {
        const kestrel::Validation v = kestrel::validate_file(file, registry);
        for (const kestrel::LoadError& e : v.errors)
            std::cout << e.what() << "\n";
        if (v.errors.empty()) {
            std::cout << file << ": ok\n";
            continue;
        }
        any_error = true;
        std::cout << file << ": " << plural(v.errors.size(), "error");
        if (v.skipped > 0)
            std::cout << " (" << plural(v.skipped, "check") << " skipped because of earlier errors)";
        std::cout << "\n";
    }
    return any_error ? 1 : 0;
}
