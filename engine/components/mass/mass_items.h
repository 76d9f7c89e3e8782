// The parts that add mass to the rigid body of <mass> (section 2.7, eq. 2.210-2.213): point masses
// (crew, passengers, baggage), fuel tanks whose contents are states, and structure groups (simple
// homogeneous shapes). Each adds its mass, first moment and inertia about O through Component::add_mass;
// the simulation sums them once a step, from the states and input signals at the step's start.
#pragma once

#include "components/registry.h"

namespace kestrel {

void register_point_mass(Registry& registry);
void register_fuel_tank(Registry& registry);
void register_structure_group(Registry& registry);

// All three: <point_mass>, <fuel_tank>, <structure_group>.
void register_mass_items(Registry& registry);

} // namespace kestrel
