// <integrator>: y = ∫ k·u dt, with optional limits on the state and a reset signal.
//
// Discretisation: the input is held over the step (zero-order hold), so the exact integral is
// z_{n+1} = z_n + k·dt·u_n: a ramp is exact at the sample times. The output is the state z_n (no
// feedthrough). Anti-windup: the state itself is clamped to [min, max], so it stops at the limit and
// leaves it as soon as the input changes sign. While <reset> exceeds 0.5 the output and state are zero (or
// the limit nearest zero); the default initial value is the same.
#include "components/fcs/fcs_reader.h"

namespace kestrel {
namespace {

class Integrator final : public FcsComponent {
public:
    explicit Integrator(const FcsReader& r) : FcsComponent(r), in_(r.input(false)), limits_(r.limits())
    {
        k_ = r.number("gain", 1.0);
        reset_ = r.optional_signal("reset");
        initial_ = limits_.clamp(0.0);
        if (auto c = r.node().child("initial")) {
            initial_ = c->quantity(r.dim(), r.unit());
            if (limits_.clamp(initial_) != initial_)
                c->fail("<initial> lies outside [<min>, <max>]");
        }
        r.ctx().add_discrete_states({r.state_name("value")});
    }

    void initial_discrete(double* z) const override { z[0] = initial_; }

    void evaluate_signals(double* signals, const double* z, TableHint* /*hints*/) const override
    {
        signals[out_] = resetting(signals) ? limits_.clamp(0.0) : z[0];
    }

    void update_discrete(double dt, const double* z, double* z_next, const double* signals) const override
    {
        z_next[0] = limits_.clamp(resetting(signals) ? 0.0 : z[0] + k_ * dt * signals[in_]);
    }

private:
    bool resetting(const double* s) const { return reset_ && s[*reset_] > 0.5; }

    SignalId in_;
    OutputLimits limits_;
    double k_ = 1.0, initial_ = 0.0;
    std::optional<SignalId> reset_;
};

} // namespace

void register_fcs_integrator(Registry& registry)
{
    add_fcs_kind<Integrator>(registry, "integrator",
                             "control system: ∫ k·u dt with state limits (anti-windup) and a reset signal");
}

} // namespace kestrel
