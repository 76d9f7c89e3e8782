// <pid>: y = clamp(kp·e + I + D, min, max) on the error e = <input>.
//
// Discretisation:
//  - I (kept in output units, so a change of ki is bumpless) integrates the error held over the step:
//    I_{n+1} = I_n + ki·dt·e_n, exact for a zero-order-held error.
//  - D is the filtered derivative kd·s/(T_f·s + 1) of e, or of −<measurement> (derivative on measurement,
//    no kick when the set point jumps). Written as (kd/T_f)·(w − x) with x the exact zero-order-hold lag
//    of w (time constant T_f), it is step invariant with direct feedthrough of the current w. The filter
//    starts settled on its first input, so a nonzero initial measurement gives no derivative kick.
//  - kp·e and D use the current input at every stage; I is the held state.
// Anti-windup (with <min>/<max>):
//  - clamp (default): the integral moves only as far as keeps the unclamped output at the limit, so the
//    integrator stops exactly at the output limit and the output leaves it as soon as the error turns.
//  - back_calculation: while saturated, İ = ki·e + (y_sat − v)/T_t, solved exactly over the step (the
//    integral relaxes with e^{-dt/T_t} toward y_sat − kp·e − D + T_t·ki·e).
//  - none.
// While <reset> exceeds 0.5 the integral is zero.
#include "components/fcs/fcs_reader.h"

#include <algorithm>

namespace kestrel {
namespace {

enum class AntiWindup : std::uint8_t { clamp, back_calculation, none };

class Pid final : public FcsComponent {
public:
    explicit Pid(const FcsReader& r) : FcsComponent(r), in_(r.input(false)), limits_(r.limits())
    {
        const XmlNode& node = r.node();
        kp_ = r.number("kp", 0.0);
        ki_ = r.number("ki", 0.0);
        kd_ = r.number("kd", 0.0);
        if (kp_ == 0.0 && ki_ == 0.0 && kd_ == 0.0)
            node.fail("a <pid> needs a nonzero <kp>, <ki> or <kd>");
        if (auto m = node.child("measurement")) {
            measurement_ = r.signal(*m);
            r.require_dimension(*m, *measurement_, r.ctx().info(in_).dim, "the error <input> is");
        }
        if (kd_ != 0.0)
            tf_ = r.time_constant("derivative_filter");
        else if (node.child("derivative_filter"))
            tf_ = r.time_constant("derivative_filter");
        const std::string aw = node.choice_attribute("anti_windup", {"clamp", "back_calculation", "none"}, "clamp");
        windup_ = aw == "clamp" ? AntiWindup::clamp : aw == "none" ? AntiWindup::none : AntiWindup::back_calculation;
        if (windup_ == AntiWindup::back_calculation)
            tt_ = r.time_constant("tracking_time");
        reset_ = r.optional_signal("reset");
        r.ctx().add_discrete_states({r.state_name("integral"), r.state_name("derivative-state"), r.state_name("settled")});
    }

    void initial_discrete(double* z) const override { z[0] = z[1] = z[2] = 0.0; }

    void evaluate_signals(double* signals, const double* z, TableHint* /*hints*/) const override
    {
        const Parts p = parts(z, signals);
        signals[out_] = limits_.clamp(p.prop + p.integral + p.deriv);
    }

    void update_discrete(double dt, const double* z, double* z_next, const double* signals) const override
    {
        const Parts p = parts(z, signals);
        const double e = signals[in_];
        const double cand = p.integral + ki_ * dt * e;
        double next = cand;
        if (windup_ == AntiWindup::clamp) {
            const double room_hi = limits_.hi - p.prop - p.deriv, room_lo = limits_.lo - p.prop - p.deriv;
            if (cand > p.integral && cand > room_hi)
                next = std::min(cand, std::max(p.integral, room_hi));
            else if (cand < p.integral && cand < room_lo)
                next = std::max(cand, std::min(p.integral, room_lo));
        } else if (windup_ == AntiWindup::back_calculation) {
            const double v = p.prop + p.integral + p.deriv, sat = limits_.clamp(v);
            if (sat != v) {
                const double target = sat - p.prop - p.deriv + tt_ * ki_ * e;
                next = target + (p.integral - target) * std::exp(-dt / tt_);
            }
        }
        z_next[0] = resetting(signals) ? 0.0 : next;
        z_next[1] = tf_ > 0.0 ? LagFactors(dt, tf_).step(p.filter, p.w) : 0.0;
        z_next[2] = 1.0;
    }

private:
    struct Parts {
        double prop, integral, deriv, w, filter;
    };
    Parts parts(const double* z, const double* s) const
    {
        Parts p{};
        const double e = s[in_];
        p.prop = kp_ * e;
        p.integral = resetting(s) ? 0.0 : z[0];
        p.w = measurement_ ? -s[*measurement_] : e;
        p.filter = z[2] != 0.0 ? z[1] : p.w;
        p.deriv = kd_ != 0.0 ? kd_ / tf_ * (p.w - p.filter) : 0.0;
        return p;
    }
    bool resetting(const double* s) const { return reset_ && s[*reset_] > 0.5; }

    SignalId in_;
    OutputLimits limits_;
    double kp_ = 0.0, ki_ = 0.0, kd_ = 0.0, tf_ = 0.0, tt_ = 1.0;
    AntiWindup windup_ = AntiWindup::clamp;
    std::optional<SignalId> measurement_, reset_;
};

} // namespace

void register_fcs_pid(Registry& registry)
{
    add_fcs_kind<Pid>(registry, "pid",
                      "control system: PID with output limits, clamping or back-calculation anti-windup, reset, "
                      "filtered derivative (optionally on the measurement)");
}

} // namespace kestrel
