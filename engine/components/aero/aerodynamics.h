// <aerodynamics>: whole-body aerodynamic coefficients (section 2.5, as the fuselage of 2.5.2 uses them).
// Forces are drag, side force and lift in aerodynamic axes turned to body axes by T(α, β) (eq. 2.47,
// 2.59), or body-axis C_X, C_Y, C_Z; moments are body-axis C_l, C_m, C_n about the moment reference
// point, positive right wing down, nose up and nose right (the usual convention; see the schema).
#pragma once

#include "components/registry.h"

namespace kestrel {

void register_aerodynamics(Registry& registry);
void register_drag_chute(Registry& registry); // drag_chute.cpp

} // namespace kestrel
