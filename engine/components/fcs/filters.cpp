// First-order filters and the unit delay, each with one discrete state x and a "settled" flag.
//
// Discretisation: exact zero-order hold (step invariant). The input is held over each step, so the lag
// state obeys x_{n+1} = e^{-dt/τ}·x_n + (1 − e^{-dt/τ})·u_n, which is the continuous lag's exact value
// at t_{n+1} for an input constant over the step. The outputs are
//   lag       1/(τs+1)                   y = x
//   lead_lag  (τ_lead·s+1)/(τ_lag·s+1)   y = D·u + (1 − D)·x,  D = τ_lead/τ_lag   (partial fractions)
//   washout   τs/(τs+1)                  y = u − x
// where u is the CURRENT input, so the direct feedthrough is exact at every RK4 stage. Step responses at
// the sample times are therefore the analytic ones: 1 − e^{-t/τ}, 1 − (1 − D)·e^{-t/τ_lag}, e^{-t/τ}.
// The unit delay holds its input for one step: y_n = u_{n-1}.
#include "components/fcs/fcs_reader.h"

namespace kestrel {
namespace {

enum class Shape : std::uint8_t { lag, lead_lag, washout, delay };

class FirstOrder final : public FcsComponent {
public:
    FirstOrder(const FcsReader& r, Shape shape) : FcsComponent(r), shape_(shape)
    {
        in_ = r.input(true);
        if (shape == Shape::lead_lag) {
            tau_ = r.time_constant("lag");
            const XmlNode lead = r.node().required_child("lead");
            const double tau_lead = lead.quantity(dim::time, "s");
            if (!(tau_lead >= 0.0))
                lead.fail("<lead> must not be negative");
            feedthrough_ = tau_lead / tau_;
        } else if (shape != Shape::delay) {
            tau_ = r.time_constant("time_constant");
        }
        start_ = r.start(Start::zero);
        r.ctx().add_discrete_states({r.state_name(shape == Shape::delay ? "previous-input" : "lag-state"),
                                     r.state_name("settled")});
    }

    void initial_discrete(double* z) const override
    {
        z[0] = 0.0;
        z[1] = start_ == Start::zero ? 1.0 : 0.0;
    }

    void evaluate_signals(double* signals, const double* z, TableHint* /*hints*/) const override
    {
        const double u = signals[in_];
        // Until the first step is taken, a filter that starts settled sits on its input.
        const double x = z[1] != 0.0 ? z[0] : u;
        double y = x;
        switch (shape_) {
        case Shape::lag:
        case Shape::delay: y = x; break;
        case Shape::lead_lag: y = feedthrough_ * u + (1.0 - feedthrough_) * x; break;
        case Shape::washout: y = u - x; break;
        }
        signals[out_] = y;
    }

    void update_discrete(double dt, const double* z, double* z_next, const double* signals) const override
    {
        const double u = signals[in_];
        const double x = z[1] != 0.0 ? z[0] : u;
        z_next[0] = shape_ == Shape::delay ? u : LagFactors(dt, tau_).step(x, u);
        z_next[1] = 1.0;
    }

private:
    Shape shape_;
    SignalId in_ = 0;
    double tau_ = 1.0, feedthrough_ = 0.0;
    Start start_ = Start::zero;
};

template <Shape S>
struct Bound final {
    static std::unique_ptr<Component> make(const XmlNode& node, BuildContext& ctx)
    {
        FcsReader r(node, ctx);
        return std::make_unique<FirstOrder>(r, S);
    }
};

} // namespace

void register_fcs_filters(Registry& registry)
{
    registry.add("lag", Bound<Shape::lag>::make, "control system: first-order lag 1/(τs+1), exact zero-order hold");
    registry.add("lead_lag", Bound<Shape::lead_lag>::make,
                 "control system: (τ_lead·s+1)/(τ_lag·s+1), exact zero-order hold with direct feedthrough");
    registry.add("washout", Bound<Shape::washout>::make,
                 "control system: washout τs/(τs+1), exact zero-order hold with direct feedthrough");
    registry.add("unit_delay", Bound<Shape::delay>::make, "control system: the input one step ago");
}

} // namespace kestrel
