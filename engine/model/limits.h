// An aircraft's <limits>: points of its structure that must not touch the ground (wingtips, tail,
// propeller tips), a never-exceed calibrated airspeed and a normal load-factor range. They are checked
// at the state of every step; what a script does when one is exceeded is its own choice (<limits
// action=…> in script.md), the simulation only reports.
#pragma once

#include "math/rotation.h"

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace kestrel {

class XmlNode;

struct StructurePoint {
    std::string name;
    Vec3 r_bas = Vec3::Zero(); // from the body reference point, body axes [m]
};

struct Limits {
    std::vector<StructurePoint> points;
    // The largest |r| of the points, set by read_limits: none touches while the ground is farther [m].
    // Unknown (infinite) in a Limits built by hand, so that every point is checked.
    double reach = std::numeric_limits<double>::infinity();
    std::optional<double> max_calibrated_airspeed; // [m/s]
    std::optional<double> min_load_factor, max_load_factor; // normal load factor, in g0
    bool empty() const { return points.empty() && !max_calibrated_airspeed && !min_load_factor && !max_load_factor; }
};

Limits read_limits(const XmlNode& node);

// The check at one state. Names are built only when a message is asked for: no allocation per step.
struct LimitCheck {
    int contact_point = -1;   // the structure point deepest at or below the ground, or −1
    double contact_depth = 0.0; // how far below [m]
    bool overspeed = false, over_g = false;
    double calibrated_airspeed = 0.0, load_factor = 0.0;
    bool any() const { return contact_point >= 0 || overspeed || over_g; }
};

// `ground_up_bas` and `ground_distance` describe the ground plane as FlightView does.
LimitCheck check_limits(const Limits& limits, const Vec3& ground_up_bas, double ground_distance,
                        double calibrated_airspeed, double load_factor);

// "structure point 'tail' touches the ground (0.031 m below)", "calibrated airspeed 170.2 kt above the
// limit of 163 kt", "normal load factor 4.12 g outside −1.52 … 3.8 g"; several joined with "; ".
std::string describe(const Limits& limits, const LimitCheck& check);

} // namespace kestrel
