// <actuator>: a first-order lag toward the command with rate and position limits (a servo or a
// hydraulic ram). Discrete states: the position and a "settled" flag.
//
// Discretisation: exact zero-order-hold lag, x_{n+1} = e^{-dt/τ}·x_n + (1 − e^{-dt/τ})·u_n; the step's
// movement is then limited to ±rate·dt and the position to [min, max]. The output is the position x_n
// (no feedthrough). This is exact at the sample times while the rate limit is either inactive or active
// for the whole step; in the one step where it engages or releases, the error is below rate·dt. Without
// <time_constant> the actuator follows its command at its rate limit.
#include "components/fcs/fcs_reader.h"

#include <algorithm>
#include <limits>

namespace kestrel {
namespace {

class Actuator final : public FcsComponent {
public:
    explicit Actuator(const FcsReader& r) : FcsComponent(r), in_(r.input(true)), limits_(r.limits())
    {
        tau_ = r.optional_time_constant("time_constant").value_or(0.0);
        if (auto c = r.node().child("rate_limit")) {
            rate_ = c->quantity(r.dim() / dim::time, r.rate_unit());
            if (!(rate_ > 0.0))
                c->fail("<rate_limit> must be positive");
        }
        if (tau_ == 0.0 && !std::isfinite(rate_))
            r.node().fail("an <actuator> needs a <time_constant>, a <rate_limit> or both");
        start_ = r.start(Start::input);
        r.ctx().add_discrete_states({r.state_name("position"), r.state_name("settled")});
    }

    void initial_discrete(double* z) const override
    {
        z[0] = limits_.clamp(0.0);
        z[1] = start_ == Start::zero ? 1.0 : 0.0;
    }

    void evaluate_signals(double* signals, const double* z, TableHint* /*hints*/) const override
    {
        signals[out_] = z[1] != 0.0 ? z[0] : limits_.clamp(signals[in_]);
    }

    void update_discrete(double dt, const double* z, double* z_next, const double* signals) const override
    {
        const double u = signals[in_];
        const double x = z[1] != 0.0 ? z[0] : limits_.clamp(u);
        double v = tau_ > 0.0 ? LagFactors(dt, tau_).step(x, u) : u;
        if (std::isfinite(rate_))
            v = std::clamp(v, x - rate_ * dt, x + rate_ * dt);
        z_next[0] = limits_.clamp(v);
        z_next[1] = 1.0;
    }

private:
    SignalId in_;
    OutputLimits limits_;
    double tau_ = 0.0, rate_ = std::numeric_limits<double>::infinity();
    Start start_ = Start::input;
};

} // namespace

void register_fcs_actuator(Registry& registry)
{
    add_fcs_kind<Actuator>(registry, "actuator", "control system: first-order lag with rate and position limits");
}

} // namespace kestrel
