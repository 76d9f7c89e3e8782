// The ground under the vehicle: a plane at an elevation above the ellipsoid, tangent to it at the
// vehicle's position (a 5 m wheelbase sees the curvature as 2e-6 m), with a surface's friction.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace kestrel {

struct Surface {
    std::string name;
    double mu_static = 0.0;
    double mu_kinetic = 0.0;
    double mu_rolling = 0.0;
};

// Tables 2-3 and 2-4 of the model document, at the middle of each published range.
const std::vector<Surface>& known_surfaces();
const Surface* find_surface(std::string_view name);

// Level ground follows the ellipsoid at `elevation`. Sloped ground is a true plane through the point
// at `elevation` below the start position, tilted by `slope` so that it falls toward the true
// azimuth `downhill` (for parking and taxi tests; over kilometres the Earth's curvature departs from it).
struct Ground {
    double elevation = 0.0; // height of the ground above the ellipsoid [m]
    double slope = 0.0;     // [rad]
    double downhill = 0.0;  // azimuth the ground falls toward [rad]
    Surface surface = known_surfaces().front();
};

} // namespace kestrel
