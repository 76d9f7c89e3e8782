// Checking files without flying them (kestrel validate): every error a file has, each located, not
// only the first; the recovery and the rule against follow-on errors are in xml/diagnostics.h.
#pragma once

#include "xml/error.h"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace kestrel {

class Registry;

struct Validation {
    std::vector<LoadError> errors; // in file order; a script's aircraft's at its <aircraft>
    std::size_t skipped = 0;       // checks not made, or errors withheld, because of earlier errors
};

// Loads `path` as the kind of file its root element names (an aircraft; a script, with the
// aircraft it names; a batch, with its scripts and its pre-flight checks) and collects its errors; an
// unknown root is one.
Validation validate_file(const std::filesystem::path& path, const Registry& registry);

// The root elements validate_file knows, for messages: "<aircraft>, <script> or <batch>".
std::string known_file_kinds();

} // namespace kestrel
