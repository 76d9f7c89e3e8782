// The fixed-wing aerodynamic components of section 2.5.1-2.5.3: <tail_off> (per half-wing),
// <fuselage> (whole body at one point) and <stabilizer type="horizontal|vertical">. Conventions in
// components/aero/aero_surface.h and schemas/tail_off.md.
#pragma once

#include "components/registry.h"

namespace kestrel {

// Registers all three.
void register_aircraft_aerodynamics(Registry& registry);

void register_tail_off(Registry& registry);
void register_fuselage(Registry& registry);
void register_stabilizer(Registry& registry);

} // namespace kestrel
