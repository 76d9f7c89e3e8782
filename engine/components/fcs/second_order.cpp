// <second_order>: ω²/(s² + 2ζωs + ω²), unit gain at steady state, with states x = (y, ẏ).
//
// Discretisation: exact zero-order hold. With the input held over the step the state relaxes toward
// x* = (u, 0), so x_{n+1} = x* + Φ·(x_n − x*) with Φ = e^{A·dt}, A = [0 1; −ω² −2ζω], found in closed
// form for every damping (under-, critically and over-damped). The output is y = x₁ (no feedthrough), so
// the step response at the sample times is the analytic one.
#include "components/fcs/fcs_reader.h"

#include <cmath>

namespace kestrel {
namespace {

// e^{A·t} for A = [0 1; −ω² −2ζω]: e^{σt}·(c·I + s·(A − σI)) with σ = −ζω.
struct Transition {
    double m00, m01, m10, m11;
};

Transition transition(double omega, double zeta, double t)
{
    const double sigma = -zeta * omega;
    const double disc = zeta * zeta - 1.0;
    double ec = 0.0, es = 0.0; // e^{σt}·c and e^{σt}·s
    if (disc < 0.0) {
        const double wd = omega * std::sqrt(-disc);
        const double e = std::exp(sigma * t);
        ec = e * std::cos(wd * t);
        es = e * std::sin(wd * t) / wd;
    } else if (disc == 0.0) {
        const double e = std::exp(sigma * t);
        ec = e;
        es = e * t;
    } else {
        const double d = omega * std::sqrt(disc);
        if (d * t < 0.5) {
            const double e = std::exp(sigma * t);
            ec = e * std::cosh(d * t);
            es = e * std::sinh(d * t) / d;
        } else {
            // The two real modes separately, so that neither cosh nor sinh overflows.
            const double e1 = std::exp((sigma + d) * t), e2 = std::exp((sigma - d) * t);
            ec = 0.5 * (e1 + e2);
            es = 0.5 * (e1 - e2) / d;
        }
    }
    // A − σI = [ζω 1; −ω² −ζω]
    return {ec + es * zeta * omega, es, -es * omega * omega, ec - es * zeta * omega};
}

class SecondOrder final : public FcsComponent {
public:
    explicit SecondOrder(const FcsReader& r) : FcsComponent(r), in_(r.input(true))
    {
        const XmlNode w = r.node().required_child("natural_frequency");
        omega_ = w.quantity(dim::angular_velocity, "rad/s");
        if (!(omega_ > 0.0))
            w.fail("<natural_frequency> must be positive");
        const XmlNode z = r.node().required_child("damping_ratio");
        zeta_ = z.quantity(dim::none);
        if (!(zeta_ >= 0.0))
            z.fail("<damping_ratio> must not be negative");
        start_ = r.start(Start::zero);
        r.ctx().add_discrete_states({r.state_name("value"), r.state_name("rate"), r.state_name("settled")});
    }

    void initial_discrete(double* z) const override
    {
        z[0] = z[1] = 0.0;
        z[2] = start_ == Start::zero ? 1.0 : 0.0;
    }

    void evaluate_signals(double* signals, const double* z, TableHint* /*hints*/) const override
    {
        signals[out_] = z[2] != 0.0 ? z[0] : signals[in_];
    }

    void update_discrete(double dt, const double* z, double* z_next, const double* signals) const override
    {
        const double u = signals[in_];
        const bool settled = z[2] != 0.0;
        const double e0 = (settled ? z[0] : u) - u, e1 = settled ? z[1] : 0.0;
        const Transition p = transition(omega_, zeta_, dt);
        z_next[0] = u + p.m00 * e0 + p.m01 * e1;
        z_next[1] = p.m10 * e0 + p.m11 * e1;
        z_next[2] = 1.0;
    }

private:
    SignalId in_;
    double omega_ = 1.0, zeta_ = 1.0;
    Start start_ = Start::zero;
};

} // namespace

void register_fcs_second_order(Registry& registry)
{
    add_fcs_kind<SecondOrder>(registry, "second_order",
                              "control system: ω²/(s²+2ζωs+ω²), exact zero-order hold for any damping");
}

} // namespace kestrel
