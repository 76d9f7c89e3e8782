// A batch as read from its file (schemas/batch.md): which scripts fly, over which sweep or dispersion of
// script and aircraft values, what the summary keeps of each flight, and what each is compared with.
#pragma once

#include "batch/random.h"
#include "io/tolerance.h"
#include "xml/units.h"
#include "xml/xml_edit.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace kestrel {

struct BatchParameter {
    std::string name;    // the summary column: "NAME [UNIT]"
    std::string unit;    // as written; "" for none
    XmlEdit edit;        // path, unit and origin; the value is set per flight
    bool aircraft = false; // the path is into the script's aircraft (aircraft/...), not the script
    std::vector<std::string> values;          // a sweep's values, as text
    std::optional<Distribution> distribution; // a dispersion's
};

// One <flight>, <sweep> or <dispersion>: the flights it makes are consecutive in the batch.
struct BatchGroup {
    enum class Kind { flight, sweep, dispersion } kind = Kind::flight;
    std::filesystem::path script;   // resolved against the batch file
    std::string script_text;        // as written, for the summary
    std::vector<BatchParameter> parameters;
    std::uint64_t flights = 1;      // a dispersion's count
    std::uint64_t seed = 0;         // a dispersion's
    std::string reference;          // <flight reference="…">: overrides <compare reference>
    std::string origin_file;        // where it is written, for messages
    int origin_line = 0;
    std::uint64_t count() const;    // the flights it makes
};

struct SummaryValue {
    enum class Kind { end, min, max } kind = Kind::end;
    std::string signal;
    std::string unit; // as written; "" for SI
    Unit to;          // the unit written
    std::string header;
    std::string origin_file;
    int origin_line = 0;
    std::string origin_element;
};

struct BatchCompare {
    std::string output;    // which of the flight's outputs, by file name
    std::string reference; // a path relative to the batch file, with {index} and {script} replaced
    std::vector<ToleranceRule> rules;
    std::string origin_file;
    int origin_line = 0;
};

struct BatchSpec {
    std::filesystem::path file; // empty for a batch of scripts given on the command line
    std::string name;
    std::vector<BatchGroup> groups;
    std::vector<SummaryValue> values;
    std::optional<BatchCompare> compare;
    // Every parameter name in first-seen order: the summary's parameter columns.
    std::vector<std::string> parameter_columns() const;
    std::uint64_t count() const;
};

// Reads a batch file; throws LoadError, located, for any bad input.
BatchSpec read_batch(const std::filesystem::path& path);

// A batch of scripts flown as they are (kestrel batch SCRIPT…).
BatchSpec batch_of_scripts(const std::vector<std::filesystem::path>& scripts);

// The root element of an XML file ("" when it cannot be read): tells a batch file from a script.
std::string root_element(const std::filesystem::path& path);

} // namespace kestrel
