// Where and how a simulation starts.
#pragma once

#include "earth/geodetic.h"
#include "math/rotation.h"

#include <optional>
#include <utility>
#include <vector>

namespace kestrel {

struct InitialConditions {
    Geodetic position{0.0, 0.0, 0.0};
    EulerAngles attitude{}; // from local NED

    enum class VelocityKind { ned, airspeed } velocity_kind = VelocityKind::ned;
    Vec3 vel_ned = Vec3::Zero();   // relative to the Earth
    double true_airspeed = 0.0;    // horizontal, relative to the air, toward `heading`
    std::optional<double> heading; // default: the yaw angle

    Vec3 rates_bas = Vec3::Zero();
    bool rates_inertial = false;   // body rates relative to inertial space (true) or to the Earth

    // Component states set by name at the start (e.g. a fuel tank's contents): index among the
    // vehicle's component states, and value in SI.
    std::vector<std::pair<std::size_t, double>> state_values;
};

} // namespace kestrel
