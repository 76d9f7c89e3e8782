// Wind: the velocity of the air relative to the Earth in local NED axes, steady or a profile of height.
// Aerodynamics sees the air-relative velocity V_air = V − V_wind.
#pragma once

#include "math/rotation.h"
#include "math/table.h"

#include <optional>
#include <vector>

namespace kestrel {

class Wind {
public:
    Wind() = default; // calm
    static Wind steady(const Vec3& wind_ned);
    // Components interpolated linearly in height, held constant beyond the ends.
    static Wind profile(std::vector<double> heights, std::vector<Vec3> wind_ned);

    bool calm() const { return calm_; }
    // `hints` points to three table hints owned by the caller.
    Vec3 wind_ned(double height, TableHint* hints) const;

    // The wind "from" a true direction at a speed, as weather reports give it, in NED.
    static Vec3 from_direction(double speed, double from_direction);

private:
    bool calm_ = true;
    Vec3 steady_ned_ = Vec3::Zero();
    std::optional<Table1D> north_, east_, down_;
};

} // namespace kestrel
