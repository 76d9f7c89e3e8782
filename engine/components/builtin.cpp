#include "components/aero/aerodynamics.h"
#include "components/aero/aircraft_aerodynamics.h"
#include "components/propulsion/propulsion.h"
#include "components/registry.h"

namespace kestrel {

void register_builtin_components(Registry& registry)
{
    register_aerodynamics(registry);
    register_aircraft_aerodynamics(registry);
    register_propulsion(registry);
}

} // namespace kestrel
