#include "components/mass/mass_items.h"

namespace kestrel {

void register_mass_items(Registry& registry)
{
    register_point_mass(registry);
    register_fuel_tank(registry);
    register_structure_group(registry);
}

} // namespace kestrel
