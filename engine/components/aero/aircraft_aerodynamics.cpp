#include "components/aero/aircraft_aerodynamics.h"

namespace kestrel {

void register_aircraft_aerodynamics(Registry& registry)
{
    register_tail_off(registry);
    register_fuselage(registry);
    register_stabilizer(registry);
}

} // namespace kestrel
