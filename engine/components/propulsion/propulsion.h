// Propulsion components (section 2.8). Today: <piston_engine>, a piston engine (eq. 2.214-2.218)
// driving a fixed-pitch <propeller> (eq. 2.219-2.222) through an optional gearbox, with the shaft speed
// as one integrated state (see schemas/piston_engine.md).
#pragma once

#include "components/registry.h"

namespace kestrel {

void register_propulsion(Registry& registry);

} // namespace kestrel
