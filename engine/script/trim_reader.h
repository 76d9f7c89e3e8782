// Reads a script's <trim> element (schemas/trim.md) into a TrimTarget, every signal resolved against
// the vehicle. Throws LoadError at the offending element for any bad input.
#pragma once

#include "trim/trim.h"
#include "model/vehicle.h"
#include "xml/document.h"

namespace kestrel {

TrimTarget read_trim(const XmlNode& node, const Vehicle& vehicle);

} // namespace kestrel
