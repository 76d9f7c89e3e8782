// <local_wind x="SIGNAL" y="SIGNAL" z="SIGNAL"/>: the velocity of the air at one surface, in body axes,
// on top of the aircraft's wind, each component from a signal (a missing one is zero). A helicopter's
// fuselage and tail fly in the main rotor's wash this way: the wash is a control law of the rotor's
// induced velocity and wake angle, written in the aircraft's XML.
#pragma once

#include "components/registry.h"

#include <array>

namespace kestrel {

class LocalWind {
public:
    void read(const XmlNode& parent, BuildContext& ctx);
    bool present() const { return present_; }
    // The air's velocity at the surface (positive z: the air moving down, as a rotor's wash).
    Vec3 velocity_bas(const double* signals) const
    {
        Vec3 v = Vec3::Zero();
        for (int i = 0; i < 3; ++i)
            if (has_[i])
                v[i] = signals[axis_[i]];
        return v;
    }

private:
    bool present_ = false;
    std::array<bool, 3> has_{false, false, false};
    std::array<SignalId, 3> axis_{0, 0, 0};
};

} // namespace kestrel
