#include "atmosphere/wind.h"

#include <cmath>

namespace kestrel {

Wind Wind::steady(const Vec3& wind_ned)
{
    Wind w;
    w.steady_ned_ = wind_ned;
    w.calm_ = wind_ned.isZero(0.0);
    return w;
}

Wind Wind::profile(std::vector<double> heights, std::vector<Vec3> wind_ned)
{
    std::vector<double> n, e, d;
    for (const auto& v : wind_ned) {
        n.push_back(v.x());
        e.push_back(v.y());
        d.push_back(v.z());
    }
    Wind w;
    w.north_.emplace(heights, n);
    w.east_.emplace(heights, e);
    w.down_.emplace(std::move(heights), d);
    w.calm_ = false;
    return w;
}

Vec3 Wind::wind_ned(double height, TableHint* hints) const
{
    if (!north_)
        return steady_ned_;
    return {(*north_)(height, hints[0]), (*east_)(height, hints[1]), (*down_)(height, hints[2])};
}

Vec3 Wind::from_direction(double speed, double from)
{
    // Air coming from the north (from = 0) moves south: −north.
    return {-speed * std::cos(from), -speed * std::sin(from), 0.0};
}

} // namespace kestrel
