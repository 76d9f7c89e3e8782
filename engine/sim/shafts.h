// The shafts of a vehicle (BuildContext::add_shaft) as the stage loop runs them: before the components,
// each link is given its shaft's speed; after them, each shaft's speed is integrated from the torques
// its links applied, I·dω/dt = Σ g_i·Q_i, and the reaction of its spinning parts' angular momentum
// h = ω·Σ g_i·I_i·s_i acts on the airframe, −(dh/dt + Ω × h), since the rigid body's equations (eq.
// 2.19-2.20) carry the airframe's inertia alone. A shaft never turns backwards: its components see
// max(ω, 0), and at ω ≤ 0 a negative dω/dt is taken as zero.
#pragma once

#include "components/component.h"
#include "components/registry.h"

#include <cstdint>
#include <vector>

namespace kestrel {

class Shafts {
public:
    Shafts() = default;
    explicit Shafts(const std::vector<BuildContext::Shaft>& shafts);
    bool empty() const { return shafts_.empty(); }

    // `x`: the whole state vector; `state_base`: where the components' states start in it.
    void give_speeds(const double* x, std::uint32_t state_base, ShaftLink* links) const;
    // Writes the shafts' derivatives into xdot and returns their moment on the airframe; writes their
    // signals too when `signals` is not null.
    Vec3 loads(const double* x, std::uint32_t state_base, const ShaftLink* links, const Vec3& omg_bas, double* xdot,
               double* signals) const;

private:
    struct Link {
        std::uint32_t link;
        double gear;
    };
    struct Shaft {
        std::uint32_t state, first_link, end_link;
        double inv_inertia;
        Vec3 spin_moment_bas; // Σ g_i·I_i·s_i
        SignalId out_acceleration, out_moment[3];
    };
    std::vector<Shaft> shafts_;
    std::vector<Link> links_;
};

} // namespace kestrel
