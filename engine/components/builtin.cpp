#include "components/aero/aerodynamics.h"
#include "components/aero/aircraft_aerodynamics.h"
#include "components/controls/control_channel.h"
#include "components/fcs/fcs.h"
#include "components/gear/landing_gear.h"
#include "components/mass/mass_items.h"
#include "components/propulsion/propulsion.h"
#include "components/registry.h"
#include "components/rotor/rotor.h"

namespace kestrel {

void register_builtin_components(Registry& registry)
{
    register_aerodynamics(registry);
    register_drag_chute(registry);
    register_aircraft_aerodynamics(registry);
    register_propulsion(registry);
    register_mass_items(registry);
    register_control_channels(registry);
    register_landing_gear(registry);
    register_fcs_components(registry);
    register_rotors(registry);
}

} // namespace kestrel
