// <tail_off>: the wing and body without the tail, evaluated per half-wing (section 2.5.1). Each half
// sees its own air velocity V_O + Ω × r_AC (eq. 2.50), so its own α and β, and makes the loads of
// eq. 2.53-2.60 with S/2. Roll damping, asymmetric stall and autorotation then come out of the tables:
// a rolling wing meets the air at a larger α on the side going down.
#include "components/aero/aero_surface.h"
#include "components/aero/aircraft_aerodynamics.h"

#include <algorithm>

namespace kestrel {
namespace {

// One half-wing's coefficients as one program: the whole wing's terms on that half's hints (the right
// half's follow the left's) and the half's own increments, so that each half runs one program.
CoefficientProgram half_program(const CoefficientSet& shared, const CoefficientSet& own, std::uint32_t hint_offset,
                                const CoefficientTables& tables, const BuildContext& ctx)
{
    Coefficient merged[6];
    for (int i = 0; i < 6; ++i) {
        merged[i].terms = shared.c[i].terms;
        for (CoefficientTerm& t : merged[i].terms)
            t.hint += hint_offset;
        merged[i].terms.insert(merged[i].terms.end(), own.c[i].terms.begin(), own.c[i].terms.end());
    }
    return CoefficientProgram(merged, tables, step_constant_in(ctx));
}

class TailOff final : public Component {
public:
    TailOff(const XmlNode& node, BuildContext& ctx)
        : Component("tail_off", node.attribute("name").value_or("tail_off"), Loads::aerodynamic)
    {
        area_ = node.child_quantity("area", dim::area);
        if (!(area_ > 0.0))
            node.required_child("area").fail("the wing area must be positive");
        mac_ = node.child_quantity("mac", dim::length);
        if (!(mac_ > 0.0))
            node.required_child("mac").fail("the mean aerodynamic chord must be positive");
        span_ = node.optional_child_quantity("span", dim::length).value_or(0.0);
        min_airspeed_ = node.optional_child_quantity("min_airspeed", dim::velocity).value_or(0.1);
        if (!(min_airspeed_ > 0.0))
            node.required_child("min_airspeed").fail("<min_airspeed> must be positive: it floors V in p·b/2V");

        // The whole-wing coefficients, evaluated once per half with a hint set per half.
        // The sets are needed only to build the per-half programs, which are what evaluate runs.
        std::uint32_t hint = 0;
        CoefficientSet shared = read_coefficient_set(node, ctx, tables_, hint);
        for (int i : {c_drag, c_lift, c_pitch})
            if (!shared.present(i))
                node.fail(std::string("a <tail_off> needs <drag>, <lift> and <pitch> coefficients; <") +
                          coefficient_element[i] + "> is missing");
        const std::uint32_t shared_hints = hint;
        ctx.add_hints(shared_hints);
        hint += shared_hints;

        const char* sides[2] = {"left", "right"};
        CoefficientSet extra[2];
        for (int s = 0; s < 2; ++s) {
            const XmlNode half = node.required_child(sides[s]);
            const XmlNode ac = half.required_child("aero_center");
            r_ac_[s] = ac.vector3(dim::length);
            const double y = r_ac_[s].y();
            if (s == 0 ? !(y < 0.0) : !(y > 0.0))
                ac.fail(std::string("the ") + sides[s] + " half-wing's aerodynamic centre must have y " +
                        (s == 0 ? "< 0" : "> 0") + " (body y points to the right wing); got y = " +
                        std::to_string(y) + " m");
            // Per-half increments (ailerons): added to this half's coefficients only.
            extra[s] = read_coefficient_set(half, ctx, tables_, hint);
            require_damping_lengths(half, extra[s], span_, mac_, "span", "mac");
        }
        for (int s = 0; s < 2; ++s)
            program_[s] = half_program(shared, extra[s], s == 0 ? 0 : shared_hints, tables_, ctx);
        // The aileron's terms, held through a step: the left half's sums first, then the right's.
        right_cache_ = program_[0].cache_count();
        ctx.add_cache(right_cache_ + program_[1].cache_count());
        require_damping_lengths(node, shared, span_, mac_, "span", "mac");
        for (const auto* set : {&shared, &extra[0], &extra[1]}) {
            uses_alpha_ = uses_alpha_ || set->uses(CoefficientVariable::Kind::alpha);
            uses_beta_ = uses_beta_ || set->uses(CoefficientVariable::Kind::beta);
        }
        ground_.read(node, ctx, hint);
        compressibility_.read(node);

        const std::string prefix = "aero/" + name() + "/";
        loads_.declare(node, ctx, prefix);
        for (int s = 0; s < 2; ++s) {
            const std::string p = prefix + sides[s] + "-";
            const std::string half = std::string("the ") + sides[s] + " half-wing's ";
            out_[s].alpha = ctx.add_output(node, p + "alpha", dim::angle, half + "local angle of attack");
            out_[s].beta = ctx.add_output(node, p + "beta", dim::angle, half + "local sideslip angle");
            out_[s].airspeed = ctx.add_output(node, p + "airspeed", dim::velocity, half + "local airspeed");
            out_[s].lift = ctx.add_output(node, p + "lift-coefficient", dim::none,
                                          half + "lift coefficient, ground effect included");
            out_[s].drag = ctx.add_output(node, p + "drag-coefficient", dim::none,
                                          half + "drag coefficient, ground effect and compressibility included");
            out_[s].roll = ctx.add_output(node, p + "roll-coefficient", dim::none,
                                          half + "rolling-moment coefficient about its AC (q·S/2·mac)");
        }
        out_ground_lift_ = ctx.add_output(node, prefix + "ground-effect-lift", dim::none, "lift factor of ground effect");
        out_ground_drag_ = ctx.add_output(node, prefix + "ground-effect-drag", dim::none, "drag factor of ground effect");
    }

    void fill_cache(const double* signals, TableHint* hints, double* cache) const override
    {
        program_[0].fill_cache(signals, tables_, hints, cache);
        program_[1].fill_cache(signals, tables_, hints, cache + right_cache_);
    }

    void evaluate(const FlightView& flight, const ComponentIo& io, ForceMoment& out) const override
    {
        double ge_lift = 1.0, ge_drag = 1.0;
        ground_.factors(flight.height_agl, io.hints, ge_lift, ge_drag);

        out = ForceMoment{};
        for (int s = 0; s < 2; ++s) {
            const LocalFlow flow = local_flow(flight, r_ac_[s], uses_alpha_ || io.outputs_wanted,
                                              uses_beta_ || io.outputs_wanted);
            CoefficientInputs in = coefficient_inputs(flow, io.signals);
            const double two_v = 2.0 * std::max(flow.angles.airspeed, min_airspeed_);
            in.rate_hat[0] = flight.omg_rel_bas.x() * span_ / two_v;
            in.rate_hat[1] = flight.omg_rel_bas.y() * mac_ / two_v;
            in.rate_hat[2] = flight.omg_rel_bas.z() * span_ / two_v;

            double coef[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
            program_[s].add_to(in, tables_, io.hints, io.cache + (s == 0 ? 0 : right_cache_), coef);
            coef[c_lift] *= ge_lift;
            coef[c_drag] *= ge_drag * compressibility_.drag_factor(flow.mach);

            apply_section_flow(flow, coef);
            const ForceMoment half = surface_loads(flow, r_ac_[s], 0.5 * area_, mac_, coef);
            out.for_bas += half.for_bas;
            out.mom_bas += half.mom_bas;
            if (!io.outputs_wanted)
                continue;
            io.signals[out_[s].alpha] = flow.alpha;
            io.signals[out_[s].beta] = flow.beta;
            io.signals[out_[s].airspeed] = flow.angles.airspeed;
            io.signals[out_[s].lift] = coef[c_lift];
            io.signals[out_[s].drag] = coef[c_drag];
            io.signals[out_[s].roll] = coef[c_roll];
        }
        if (!io.outputs_wanted)
            return;
        io.signals[out_ground_lift_] = ge_lift;
        io.signals[out_ground_drag_] = ge_drag;
        loads_.write(io.signals, out);
    }

private:
    struct HalfSignals {
        SignalId alpha = 0, beta = 0, airspeed = 0, lift = 0, drag = 0, roll = 0;
    };
    double area_ = 0.0, mac_ = 0.0, span_ = 0.0, min_airspeed_ = 0.1;
    bool uses_alpha_ = false, uses_beta_ = false; // by the coefficients
    Vec3 r_ac_[2] = {Vec3::Zero(), Vec3::Zero()}; // left, right
    CoefficientTables tables_;
    CoefficientProgram program_[2]; // per half: half_program
    std::uint32_t right_cache_ = 0; // where the right half's held sums start in its step cache
    GroundEffect ground_;
    Compressibility compressibility_;
    LoadSignals loads_;
    HalfSignals out_[2];
    SignalId out_ground_lift_ = 0, out_ground_drag_ = 0;
};

} // namespace

void register_tail_off(Registry& registry)
{
    registry.add(
        "tail_off",
        [](const XmlNode& node, BuildContext& ctx) -> std::unique_ptr<Component> {
            return std::make_unique<TailOff>(node, ctx);
        },
        "wing and body without the tail, per half-wing at its own aerodynamic centre (section 2.5.1)");
}

} // namespace kestrel
