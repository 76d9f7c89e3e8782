// Reads a script's <variable>s and <event>s: triggers (time or condition, once or repeating, with a
// delay) and actions (set, ramp, approach, increment, notify, end).
#pragma once

#include "script/scenario.h"
#include "xml/document.h"

#include <vector>

namespace kestrel {

class Diagnostics;
// With `diag`, each <variable> is read on its own (xml/diagnostics.h); one that fails is left out.
std::vector<VariableSpec> read_variables(const XmlNode& root, const Vehicle& vehicle, Diagnostics* diag = nullptr);

// Resolves names in conditions: signals (names with a '/', and "time") and script variables.
NameResolver make_resolver(const Vehicle& vehicle, const std::vector<VariableSpec>& variables);

// Parses the condition in attribute `attr` of `node`, failing at the node with the parser's message.
Condition read_condition(const XmlNode& node, const char* attr, const NameResolver& resolve);

EventSpec read_event(const XmlNode& node, const Vehicle& vehicle, const std::vector<VariableSpec>& variables);

} // namespace kestrel
