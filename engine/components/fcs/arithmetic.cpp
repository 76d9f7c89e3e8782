// Memoryless parts: gain, sum, product, limiter, deadband. Each is a function of the current inputs, so it
// is exact at every RK4 stage.
#include "components/fcs/fcs_reader.h"

#include <algorithm>

namespace kestrel {
namespace {

// y = k·u; k is in SI (output per input), so its dimension is the output's over the input's.
class Gain final : public FcsComponent {
public:
    explicit Gain(const FcsReader& r) : FcsComponent(r), in_(r.input(false))
    {
        k_ = r.node().child_quantity("gain", dim::none);
    }
    void evaluate_signals(double* signals, const double* /*z*/, TableHint* /*hints*/) const override
    {
        signals[out_] = k_ * signals[in_];
    }

private:
    SignalId in_;
    double k_ = 1.0;
};

// y = Σ wᵢ·uᵢ + bias; the inputs have the output's dimension and the weights are pure numbers.
class Sum final : public FcsComponent {
public:
    explicit Sum(const FcsReader& r) : FcsComponent(r)
    {
        for (const auto& in : r.inputs(1)) {
            Term t;
            t.id = r.signal(in);
            r.require_dimension(in, t.id, r.dim(), "this <sum>'s output is", true);
            if (in.attribute("weight"))
                t.weight = in.attribute_quantity("weight", dim::none);
            terms_.push_back(t);
        }
        bias_ = r.node().optional_child_quantity("bias", r.dim(), r.unit()).value_or(0.0);
    }
    void evaluate_signals(double* signals, const double* /*z*/, TableHint* /*hints*/) const override
    {
        double y = bias_;
        for (const auto& t : terms_)
            y += t.weight * signals[t.id];
        signals[out_] = y;
    }

private:
    struct Term {
        SignalId id = 0;
        double weight = 1.0;
    };
    std::vector<Term> terms_;
    double bias_ = 0.0;
};

// y = k·Πuᵢ; the output's dimension is the product of the inputs'.
class Product final : public FcsComponent {
public:
    explicit Product(const FcsReader& r) : FcsComponent(r)
    {
        Dimension d;
        for (const auto& in : r.inputs(2)) {
            ids_.push_back(r.signal(in));
            d = d * r.ctx().info(ids_.back()).dim;
        }
        if (!(d == r.dim()))
            r.node().fail("the product of the inputs is " + describe(d) + " [" + si_unit_name(d) +
                          "] but the output is " + describe(r.dim()) + "; set unit=\"…\" to a unit of " + describe(d));
        k_ = r.number("gain", 1.0);
    }
    void evaluate_signals(double* signals, const double* /*z*/, TableHint* /*hints*/) const override
    {
        double y = k_;
        for (SignalId id : ids_)
            y *= signals[id];
        signals[out_] = y;
    }

private:
    std::vector<SignalId> ids_;
    double k_ = 1.0;
};

// y = clamp(u, min, max).
class Limiter final : public FcsComponent {
public:
    explicit Limiter(const FcsReader& r) : FcsComponent(r), in_(r.input(true)), limits_(r.limits())
    {
        if (!limits_.any())
            r.node().fail("a <limiter> needs <min>, <max> or both");
    }
    void evaluate_signals(double* signals, const double* /*z*/, TableHint* /*hints*/) const override
    {
        signals[out_] = limits_.clamp(signals[in_]);
    }

private:
    SignalId in_;
    OutputLimits limits_;
};

// Zero within ±width/2 of zero, the input moved toward zero by width/2 outside it (continuous).
class Deadband final : public FcsComponent {
public:
    explicit Deadband(const FcsReader& r) : FcsComponent(r), in_(r.input(true))
    {
        const XmlNode w = r.node().required_child("width");
        half_ = 0.5 * w.quantity(r.dim(), r.unit());
        if (!(half_ >= 0.0))
            w.fail("<width> must not be negative");
        k_ = r.number("gain", 1.0);
    }
    void evaluate_signals(double* signals, const double* /*z*/, TableHint* /*hints*/) const override
    {
        const double u = signals[in_];
        const double y = u > half_ ? u - half_ : (u < -half_ ? u + half_ : 0.0);
        signals[out_] = k_ * y;
    }

private:
    SignalId in_;
    double half_ = 0.0, k_ = 1.0;
};

} // namespace

void register_fcs_arithmetic(Registry& registry)
{
    add_fcs_kind<Gain>(registry, "gain", "control system: y = k·u");
    add_fcs_kind<Sum>(registry, "sum", "control system: y = Σ wᵢ·uᵢ + bias");
    add_fcs_kind<Product>(registry, "product", "control system: y = k·Π uᵢ");
    add_fcs_kind<Limiter>(registry, "limiter", "control system: y = clamp(u, min, max)");
    add_fcs_kind<Deadband>(registry, "deadband", "control system: zero within ±width/2, continuous outside");
}

} // namespace kestrel
