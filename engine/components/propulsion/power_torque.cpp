#include "components/propulsion/power_torque.h"

#include <cmath>

namespace kestrel {

double min_speed_child(const XmlNode& node)
{
    const auto c = node.child("min_speed");
    if (!c)
        return default_min_speed;
    const double v = c->quantity(dim::angular_velocity, "rpm");
    if (!(v > 0.0) || !std::isfinite(v))
        c->fail("<min_speed> (below it the torque P/ω is rounded off to stay finite) must be positive and finite");
    return v;
}

} // namespace kestrel
