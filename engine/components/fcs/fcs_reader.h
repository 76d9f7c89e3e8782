// What every control-system component shares: the reading of its name, output signal and unit, of the
// signals it reads (declared above it, never its own output: that would be an algebraic loop), of its
// parameters in the output's unit, and the base class that writes the one output.
#pragma once

#include "components/registry.h"

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace kestrel {

// A value that is either a signal or a constant (switch branches, selector cases).
struct Operand {
    bool is_signal = false;
    SignalId id = 0;
    double constant = 0.0;
    double value(const double* signals) const { return is_signal ? signals[id] : constant; }
};

// Optional lower and upper bounds; absent ones are infinite.
struct OutputLimits {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool any() const { return std::isfinite(lo) || std::isfinite(hi); }
    double clamp(double v) const { return v < lo ? lo : (v > hi ? hi : v); }
};

// How a component with memory starts: at rest with zero states, or settled on its first input.
enum class Start { zero, input };

class FcsReader {
public:
    // Reads `name`, `output` and `unit` and declares the output signal.
    FcsReader(const XmlNode& node, BuildContext& ctx);

    const XmlNode& node() const { return node_; }
    BuildContext& ctx() const { return ctx_; }
    const std::string& kind() const { return kind_; }
    const std::string& name() const { return name_; }
    const std::string& output_name() const { return output_name_; }
    SignalId output() const { return output_; }
    const Dimension& dim() const { return dim_; }
    // The output's unit as written, the default unit of parameters in the output's dimension (nullptr: SI).
    const char* unit() const { return unit_.empty() ? nullptr : unit_.c_str(); }
    // The default unit of a rate of the output ("deg/s" for unit="deg", "1/s" when dimensionless).
    const char* rate_unit() const { return rate_unit_.c_str(); }
    // "fcs/<name>/<what>": names of discrete states, for save files and messages.
    std::string state_name(const char* what) const { return "fcs/" + name_ + "/" + what; }

    // The signal `name`, read at `where`: declared above, not this component's own output.
    SignalId signal(const XmlNode& where, const std::string& name) const;
    SignalId signal(const XmlNode& where) const { return signal(where, where.text()); }
    // The required <input>; with `same_dimension` its dimension must be the output's.
    SignalId input(bool same_dimension) const;
    std::optional<SignalId> optional_signal(const char* child) const;
    // Every <input> (at least `min_count`), each checked against the output's dimension when asked.
    std::vector<XmlNode> inputs(std::size_t min_count) const;
    // Fails unless signal `id` has dimension `expected`; `why` ends "… is" (is_output: advise a unit).
    void require_dimension(const XmlNode& where, SignalId id, const Dimension& expected, const char* why,
                           bool is_output = false) const;
    // A number in the output's unit, or a signal of the output's dimension.
    Operand operand(const XmlNode& where) const;

    // A required, positive time constant (default unit s).
    double time_constant(const char* child) const;
    std::optional<double> optional_time_constant(const char* child) const;
    // A plain number (gains are SI: output per input).
    double number(const char* child, double fallback) const;
    // Optional <min>/<max> in the output's unit; min < max when both are given.
    OutputLimits limits() const;
    // The `start` attribute: "zero" or "input".
    Start start(Start fallback) const;
    // The `sampling` attribute: "stage" (the default: evaluated at every RK4 stage) or "step"
    // (Component::sampled).
    bool sampled() const { return sampled_; }

private:
    const XmlNode& node_;
    BuildContext& ctx_;
    std::string kind_, name_, output_name_, unit_, rate_unit_;
    Dimension dim_;
    SignalId output_ = 0;
    bool sampled_ = false;
};

// The base of every control-system component: no force, one output, a map of signals.
class FcsComponent : public SignalMap {
protected:
    explicit FcsComponent(const FcsReader& r) : SignalMap(r.kind(), r.name()), out_(r.output()), sampled_(r.sampled())
    {
    }
    bool sampled() const final { return sampled_; }
    SignalId out_;

private:
    bool sampled_;
};

// One step of the exact zero-order-hold first-order lag, x_{n+1} = e^{-dt/τ}·x_n + (1 − e^{-dt/τ})·u_n,
// written as u + e^{-dt/τ}·(x − u). Near a constant input, rounding would stall it some tens of units in
// the last place short (when (1 − e^{-dt/τ})·|x − u| < ½ulp); a state that can no longer move is settled
// there, so it snaps to u and a washout's steady output is exactly zero.
struct LagFactors {
    double keep;
    LagFactors(double dt, double tau) : keep(std::exp(-dt / tau)) {}
    double step(double x, double u) const
    {
        const double next = u + keep * (x - u);
        return next == x ? u : next;
    }
};

// Per-file registration, gathered by register_fcs_components.
void register_fcs_arithmetic(Registry& registry); // gain, sum, product, limiter, deadband
void register_fcs_switching(Registry& registry);  // switch, selector
void register_fcs_schedule(Registry& registry);   // table
void register_fcs_filters(Registry& registry);    // lag, lead_lag, washout, unit_delay
void register_fcs_second_order(Registry& registry);
void register_fcs_integrator(Registry& registry);
void register_fcs_pid(Registry& registry);
void register_fcs_rate_limiter(Registry& registry);
void register_fcs_actuator(Registry& registry);
void register_fcs_sensor(Registry& registry);

// Registers `T` (constructed from an FcsReader) under `element`.
template <class T>
void add_fcs_kind(Registry& registry, const char* element, const char* summary)
{
    registry.add(
        element,
        [](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
            FcsReader reader(node, ctx);
            return std::make_unique<T>(reader);
        },
        summary);
}

} // namespace kestrel
