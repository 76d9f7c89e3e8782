#include "earth/ground.h"

namespace kestrel {

const std::vector<Surface>& known_surfaces()
{
    // Static and kinetic friction from table 2-3, rolling friction from table 2-4 (concrete's range
    // for concrete, tarmac's for tarmac, dirt's for dirt and grass; snow and ice take tarmac's rolling
    // value, the table giving none).
    static const std::vector<Surface> surfaces = {
        {"concrete_dry", 0.90, 0.75, 0.0135}, {"concrete_wet", 0.70, 0.55, 0.0135},
        {"tarmac_dry", 0.75, 0.65, 0.011},    {"tarmac_wet", 0.45, 0.35, 0.011},
        {"dirt_dry", 0.55, 0.25, 0.085},      {"dirt_wet", 0.35, 0.25, 0.085},
        {"grass", 0.55, 0.25, 0.05},          {"snow", 0.25, 0.25, 0.011},
        {"ice", 0.10, 0.075, 0.011},
    };
    return surfaces;
}

const Surface* find_surface(std::string_view name)
{
    for (const auto& s : known_surfaces())
        if (s.name == name)
            return &s;
    return nullptr;
}

} // namespace kestrel
