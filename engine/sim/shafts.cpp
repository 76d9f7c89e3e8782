#include "sim/shafts.h"

#include <algorithm>

namespace kestrel {

Shafts::Shafts(const std::vector<BuildContext::Shaft>& shafts)
{
    for (const auto& s : shafts) {
        Shaft run{s.state, static_cast<std::uint32_t>(links_.size()), 0, 1.0 / s.inertia, s.spin_moment_bas,
                  s.out_acceleration, {s.out_moment[0], s.out_moment[1], s.out_moment[2]}};
        for (const auto& [link, gear] : s.links)
            links_.push_back({link, gear});
        run.end_link = static_cast<std::uint32_t>(links_.size());
        shafts_.push_back(run);
    }
}

void Shafts::give_speeds(const double* x, std::uint32_t state_base, ShaftLink* links) const
{
    for (const Shaft& s : shafts_) {
        const double omega = std::max(x[state_base + s.state], 0.0);
        for (std::uint32_t i = s.first_link; i < s.end_link; ++i)
            links[links_[i].link] = {links_[i].gear * omega, 0.0};
    }
}

Vec3 Shafts::loads(const double* x, std::uint32_t state_base, const ShaftLink* links, const Vec3& omg_bas,
                   double* xdot, double* signals) const
{
    Vec3 mom_bas = Vec3::Zero();
    for (const Shaft& s : shafts_) {
        const double omega_raw = x[state_base + s.state];
        double torque = 0.0;
        for (std::uint32_t i = s.first_link; i < s.end_link; ++i)
            torque += links_[i].gear * links[links_[i].link].torque;
        double omega_dot = torque * s.inv_inertia;
        if (omega_raw <= 0.0 && omega_dot < 0.0)
            omega_dot = 0.0;
        xdot[state_base + s.state] = omega_dot;
        const Vec3 h_bas = std::max(omega_raw, 0.0) * s.spin_moment_bas;
        const Vec3 reaction_bas = -(omega_dot * s.spin_moment_bas + omg_bas.cross(h_bas));
        mom_bas += reaction_bas;
        if (!signals)
            continue;
        signals[s.out_acceleration] = omega_dot;
        for (int i = 0; i < 3; ++i)
            signals[s.out_moment[i]] = reaction_bas[i];
    }
    return mom_bas;
}

} // namespace kestrel
