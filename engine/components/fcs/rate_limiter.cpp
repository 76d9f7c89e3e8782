// <rate_limiter>: the output follows the input but moves at most <rising> per second up and <falling>
// per second down. Discrete states: the last sample's output and its time, and a "settled" flag.
//
// At any evaluation at time t within step n the output is clamp(u(t), y_{n-1} − falling·(t − t_{n-1}),
// y_{n-1} + rising·(t − t_{n-1})): the current input with direct feedthrough, limited relative to the
// output at the previous sample. At the sample times this is the exact discrete rate limiter
// y_n = clamp(u_n, y_{n-1} ± rate·dt), so a ramp's slope is exactly the rate.
#include "components/fcs/fcs_reader.h"

#include <limits>

namespace kestrel {
namespace {

class RateLimiter final : public FcsComponent {
public:
    explicit RateLimiter(const FcsReader& r) : FcsComponent(r), in_(r.input(true))
    {
        const Dimension rate = r.dim() / dim::time;
        const auto rate_of = [&](const char* child, double& out) {
            if (auto c = r.node().child(child)) {
                out = c->quantity(rate, r.rate_unit());
                if (!(out > 0.0))
                    c->fail("<" + std::string(child) + "> must be positive (a magnitude)");
                return true;
            }
            return false;
        };
        const bool rising = rate_of("rising", rising_);
        const bool falling = rate_of("falling", falling_);
        if (!rising && !falling)
            r.node().fail("a <rate_limiter> needs <rising>, <falling> or both");
        time_ = r.ctx().read_signal(r.node(), "time"); // the stage's time: never constant over a step
        start_ = r.start(Start::input);
        r.ctx().add_discrete_states(
            {r.state_name("last-output"), r.state_name("last-time"), r.state_name("settled")});
    }

    void initial_discrete(double* z) const override { z[0] = z[1] = z[2] = 0.0; }

    void evaluate_signals(double* signals, const double* z, TableHint* /*hints*/) const override
    {
        const double u = signals[in_];
        if (z[2] == 0.0) {
            // Before the first sample there is no last output: start on the input, or at zero.
            signals[out_] = start_ == Start::input ? u : 0.0;
            return;
        }
        const double since = signals[time_] - z[1];
        // Written as comparisons so that an absent (infinite) rate never forms ∞·0.
        const double hi = z[0] + rising_ * since, lo = z[0] - falling_ * since;
        double y = u;
        if (y > hi)
            y = hi;
        if (y < lo)
            y = lo;
        signals[out_] = y;
    }

    void update_discrete(double, const double*, double* z_next, const double* signals) const override
    {
        z_next[0] = signals[out_]; // this step's output at its start, y_n
        z_next[1] = signals[time_];
        z_next[2] = 1.0;
    }

private:
    SignalId in_, time_ = 0;
    double rising_ = std::numeric_limits<double>::infinity(), falling_ = std::numeric_limits<double>::infinity();
    Start start_ = Start::input;
};

} // namespace

void register_fcs_rate_limiter(Registry& registry)
{
    add_fcs_kind<RateLimiter>(registry, "rate_limiter", "control system: the input with its rising and falling rates limited");
}

} // namespace kestrel
