// <sensor>: what an instrument reports of a signal: an optional first-order lag, a bias, Gaussian
// noise and quantization, in that order: y = q·round((lag(u) + bias + σ·n_k)/q).
// Discrete states: the lag state, the noise counter k, the current noise sample and a "settled" flag.
//
// Discretisation: the lag is the exact zero-order-hold one (see filters.cpp); without <time_constant>
// the input passes straight through. The noise is a sample-and-hold sequence: one standard normal sample
// per step, n_k = gaussian_sample(seed, k) (noise.h), held over the step's RK4 stages. The counter is a
// discrete state, so the same seed gives bit-identical runs and a restored state resumes the sequence.
#include "components/fcs/fcs_reader.h"
#include "components/fcs/noise.h"

#include <charconv>
#include <cmath>

namespace kestrel {
namespace {

class Sensor final : public FcsComponent {
public:
    explicit Sensor(const FcsReader& r) : FcsComponent(r), in_(r.input(true))
    {
        tau_ = r.optional_time_constant("time_constant").value_or(0.0);
        bias_ = r.node().optional_child_quantity("bias", r.dim(), r.unit()).value_or(0.0);
        if (auto q = r.node().child("quantization")) {
            step_ = q->quantity(r.dim(), r.unit());
            if (!(step_ > 0.0))
                q->fail("<quantization> must be positive (the size of one count)");
        }
        seed_ = name_seed(r.name());
        if (auto n = r.node().child("noise")) {
            sigma_ = n->quantity(r.dim(), r.unit());
            if (!(sigma_ >= 0.0))
                n->fail("<noise> is a standard deviation and must not be negative");
            if (auto s = n->attribute("seed")) {
                const auto [end, ec] = std::from_chars(s->data(), s->data() + s->size(), seed_);
                if (ec != std::errc() || end != s->data() + s->size())
                    n->fail("attribute 'seed' = '" + *s + "' must be a whole number from 0 to 18446744073709551615");
            }
        }
        run_seed_ = r.ctx().read_signal(r.node(), "random/seed");
        start_ = r.start(Start::input);
        r.ctx().add_discrete_states({r.state_name("lag-state"), r.state_name("noise-counter"),
                                     r.state_name("noise-sample"), r.state_name("settled")});
    }

    void initial_discrete(double* z) const override
    {
        z[0] = 0.0;
        z[1] = 0.0;
        z[2] = noise(0, 0);
        z[3] = start_ == Start::zero ? 1.0 : 0.0;
    }

    void evaluate_signals(double* signals, const double* z, TableHint* /*hints*/) const override
    {
        const double u = signals[in_];
        const double seen = tau_ > 0.0 && z[3] != 0.0 ? z[0] : u;
        double y = seen + bias_ + z[2];
        if (step_ > 0.0)
            y = step_ * std::round(y / step_);
        signals[out_] = y;
    }

    void update_discrete(double dt, const double* z, double* z_next, const double* signals) const override
    {
        const double u = signals[in_];
        z_next[0] = tau_ > 0.0 ? LagFactors(dt, tau_).step(z[3] != 0.0 ? z[0] : u, u) : 0.0;
        const double k = z[1] + 1.0;
        z_next[1] = k;
        z_next[2] = noise(static_cast<std::uint64_t>(k), static_cast<std::uint64_t>(std::llround(signals[run_seed_])));
        z_next[3] = 1.0;
    }

private:
    // The stream is the component's seed, mixed with the run's seed when a script sets one (from the
    // first step on; the sample at the start is the component's alone).
    double noise(std::uint64_t k, std::uint64_t run) const
    {
        if (!(sigma_ > 0.0))
            return 0.0;
        return sigma_ * gaussian_sample(run == 0 ? seed_ : splitmix64(seed_, run), k);
    }

    SignalId in_;
    SignalId run_seed_ = 0;
    double tau_ = 0.0, bias_ = 0.0, step_ = 0.0, sigma_ = 0.0;
    std::uint64_t seed_ = 0;
    Start start_ = Start::input;
};

} // namespace

void register_fcs_sensor(Registry& registry)
{
    add_fcs_kind<Sensor>(registry, "sensor", "control system: lag, bias, seeded Gaussian noise and quantization");
}

} // namespace kestrel
