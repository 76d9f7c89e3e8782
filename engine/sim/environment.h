// The world a simulation flies in: the planet (shape, rotation, gravity), the atmosphere and the wind.
#pragma once

#include "atmosphere/us1976.h"
#include "atmosphere/wind.h"
#include "earth/ground.h"
#include "earth/planet.h"

namespace kestrel {

struct Environment {
    Planet planet = wgs84();
    StandardAtmosphere1976 atmosphere{};
    Wind wind{};
    Ground ground{};
};

} // namespace kestrel
