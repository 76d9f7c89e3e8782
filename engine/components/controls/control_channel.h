// <control_channel>: a pure map from a pilot input (controls/elevator −1…1, controls/flaps 0…1) to a
// deflection or command signal through a 1-D table, clamped at its ends. The channel declares its
// output, so components below it (aerodynamics) read the deflection in the same evaluation.
#pragma once

#include "components/registry.h"

namespace kestrel {

void register_control_channels(Registry& registry);

} // namespace kestrel
