// <wheel>: one landing gear leg (section 2.6). A strut from its attachment point to the unloaded tyre
// bottom meets the ground plane (eq. 2.206-2.207); a spring-damper along the ground normal pushes and
// never pulls (eq. 2.208 with the erratum F_N = max(0, k·x + c·ẋ)); the tyre's friction in the ground
// plane is a bristle with two states (see tyre_friction.h), with rolling friction, brakes blending it
// into braking friction, nose-wheel steering and castering. The schema is schemas/wheel.md.
#pragma once

#include "components/registry.h"

namespace kestrel {

void register_landing_gear(Registry& registry);

} // namespace kestrel
