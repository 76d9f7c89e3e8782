#include "model/limits.h"

#include "xml/document.h"

#include <algorithm>
#include <cstdio>

namespace kestrel {

Limits read_limits(const XmlNode& node)
{
    Limits limits;
    limits.reach = 0.0;
    for (const auto& p : node.children("structure_point")) {
        StructurePoint point;
        point.name = p.required_attribute("name");
        for (const auto& other : limits.points)
            if (other.name == point.name)
                p.fail("a structure point named '" + point.name + "' already exists");
        point.r_bas = p.vector3(dim::length);
        limits.points.push_back(point);
        limits.reach = std::max(limits.reach, point.r_bas.norm());
    }
    if (auto v = node.child("max_calibrated_airspeed")) {
        limits.max_calibrated_airspeed = v->quantity(dim::velocity);
        if (!(*limits.max_calibrated_airspeed > 0.0))
            v->fail("the never-exceed speed must be positive");
    }
    if (auto n = node.child("load_factor")) {
        if (n->attribute("min"))
            limits.min_load_factor = n->attribute_quantity("min", dim::none);
        if (n->attribute("max"))
            limits.max_load_factor = n->attribute_quantity("max", dim::none);
        if (!limits.min_load_factor && !limits.max_load_factor)
            n->fail("give min=\"…\", max=\"…\" or both (in g)");
        if (limits.min_load_factor && limits.max_load_factor && !(*limits.min_load_factor < *limits.max_load_factor))
            n->fail("min must be below max");
        if (limits.max_load_factor && !(*limits.max_load_factor > 1.0))
            n->fail("max must be above 1 g, or level flight would exceed it");
        if (limits.min_load_factor && !(*limits.min_load_factor < 1.0))
            n->fail("min must be below 1 g, or level flight would exceed it");
    }
    if (limits.empty())
        node.fail("expected <structure_point>, <max_calibrated_airspeed> or <load_factor>");
    return limits;
}

LimitCheck check_limits(const Limits& limits, const Vec3& ground_up_bas, double ground_distance,
                        double calibrated_airspeed, double load_factor)
{
    LimitCheck c;
    // A point is at ground_distance + up·r, and |up·r| <= |r|: in flight none can touch.
    const std::size_t points = ground_distance > limits.reach ? 0 : limits.points.size();
    for (std::size_t i = 0; i < points; ++i) {
        const double height = ground_distance + ground_up_bas.dot(limits.points[i].r_bas);
        if (height <= 0.0 && -height >= c.contact_depth) {
            c.contact_point = static_cast<int>(i);
            c.contact_depth = -height;
        }
    }
    c.calibrated_airspeed = calibrated_airspeed;
    c.load_factor = load_factor;
    c.overspeed = limits.max_calibrated_airspeed && calibrated_airspeed > *limits.max_calibrated_airspeed;
    c.over_g = (limits.max_load_factor && load_factor > *limits.max_load_factor) ||
               (limits.min_load_factor && load_factor < *limits.min_load_factor);
    return c;
}

std::string describe(const Limits& limits, const LimitCheck& c)
{
    constexpr double kt = 1852.0 / 3600.0;
    std::string text;
    char buffer[160];
    const auto add = [&] {
        if (!text.empty())
            text += "; ";
        text += buffer;
    };
    if (c.contact_point >= 0) {
        std::snprintf(buffer, sizeof buffer, "structure point '%s' touches the ground (%.3f m below)",
                      limits.points[static_cast<std::size_t>(c.contact_point)].name.c_str(), c.contact_depth);
        add();
    }
    if (c.overspeed) {
        std::snprintf(buffer, sizeof buffer, "calibrated airspeed %.1f kt above the limit of %.1f kt",
                      c.calibrated_airspeed / kt, *limits.max_calibrated_airspeed / kt);
        add();
    }
    if (c.over_g) {
        const auto& lo = limits.min_load_factor;
        const auto& hi = limits.max_load_factor;
        if (lo && hi)
            std::snprintf(buffer, sizeof buffer, "normal load factor %.2f g outside %.2f to %.2f g", c.load_factor, *lo, *hi);
        else
            std::snprintf(buffer, sizeof buffer, "normal load factor %.2f g %s the limit of %.2f g", c.load_factor,
                          hi ? "above" : "below", hi ? *hi : *lo);
        add();
    }
    return text;
}

} // namespace kestrel
