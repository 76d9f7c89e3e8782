#include "trim/trim.h"

#include "earth/geodetic.h"
#include "sim/simulation.h"
#include "trim/trim_problem.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace kestrel {
namespace {

// "12.5 deg", "0.3 m/s", "1": angles in degrees, since that is how people read them.
std::string show(double value, const Dimension& d)
{
    std::ostringstream out;
    out.precision(6);
    constexpr double deg = std::numbers::pi / 180.0;
    if (d == dim::angle)
        out << value / deg << " deg";
    else if (d == dim::angular_velocity)
        out << value / deg << " deg/s";
    else {
        out << value;
        const std::string unit = si_unit_name(d);
        if (unit != "1")
            out << ' ' << unit;
    }
    return out.str();
}

std::string limits_text(const std::vector<TrimVariable>& vars)
{
    std::string text;
    for (const auto& v : vars) {
        if (v.at_limit == 0)
            continue;
        text += (text.empty() ? "" : ", ") + v.name + " (at its " + (v.at_limit < 0 ? "minimum " : "maximum ") +
                show(v.at_limit < 0 ? v.min : v.max, v.dim) + ")";
    }
    return text;
}

} // namespace

TrimTarget::Unknowns resolved_unknowns(const TrimTarget& target, double true_airspeed)
{
    using Unknowns = TrimTarget::Unknowns;
    if (target.mode == TrimTarget::Mode::ground || target.mode == TrimTarget::Mode::climb)
        return Unknowns::air_angles;
    if (target.unknowns != Unknowns::automatic)
        return target.unknowns;
    return true_airspeed < attitude_below_airspeed ? Unknowns::attitude : Unknowns::air_angles;
}

std::string target_error(const TrimTarget& t)
{
    using Mode = TrimTarget::Mode;
    using Unknowns = TrimTarget::Unknowns;
    if (t.height && !(*t.height >= min_file_height && *t.height <= max_file_height))
        return "the height must lie within -10 km and 1000 km";
    if (t.mode == Mode::ground)
        return t.climb_rate != 0.0 ? "a ground trim has no climb rate" : "";
    if (!std::isfinite(t.airspeed) || t.airspeed < 0.0)
        return "the airspeed must be positive, or 0 for a hover";
    if (t.airspeed == 0.0 && t.mode != Mode::level)
        return std::string("a ") + trim_mode_name(t.mode) + " trim needs a positive airspeed (only a level trim may hover)";
    if (t.airspeed == 0.0 && t.unknowns == Unknowns::air_angles)
        return "alpha is not defined at zero airspeed; trim a hover with unknowns=\"attitude\" (or \"auto\")";
    if (t.mode == Mode::climb && t.unknowns == Unknowns::attitude)
        return "a climb trim solves for α and leaves the climb rate free; for a given climb rate with the attitude "
               "unknowns, use mode=\"level\" with climb_rate";
    if (t.mode == Mode::climb && t.climb_rate != 0.0)
        return "a climb trim leaves the climb rate free (the settings fix it); give climb_rate with mode=\"level\"";
    if (!std::isfinite(t.climb_rate))
        return "the climb rate must be finite";
    if (t.airspeed == 0.0 && t.sideslip != 0.0)
        return "sideslip has no meaning in a hover: there is no air-relative velocity";
    if ((t.airspeed_kind == TrimTarget::Airspeed::true_airspeed || t.airspeed == 0.0) &&
        std::abs(t.climb_rate) > t.airspeed)
        return "the climb rate (" + std::to_string(t.climb_rate) + " m/s) exceeds the airspeed (" +
               std::to_string(t.airspeed) + " m/s): |climb_rate| ≤ airspeed, and a hover has none";
    if (t.unknowns == Unknowns::attitude && t.axes == TrimTarget::Axes::longitudinal && t.sideslip != 0.0)
        return "a longitudinal trim with unknowns=\"attitude\" holds the wings level at zero sideslip";
    return "";
}

const char* trim_unknowns_name(TrimTarget::Unknowns unknowns)
{
    switch (unknowns) {
    case TrimTarget::Unknowns::automatic: return "auto";
    case TrimTarget::Unknowns::air_angles: return "air_angles";
    case TrimTarget::Unknowns::attitude: return "attitude";
    }
    return "?";
}

const char* trim_mode_name(TrimTarget::Mode mode)
{
    switch (mode) {
    case TrimTarget::Mode::level: return "level";
    case TrimTarget::Mode::climb: return "climb";
    case TrimTarget::Mode::turn: return "turn";
    case TrimTarget::Mode::ground: return "ground";
    }
    return "?";
}

void apply_trim(Simulation& sim, const TrimResult& result, double start_time)
{
    sim.reset(result.initial, start_time);
    for (const auto& in : result.inputs)
        sim.set_input(in.signal, in.value);
}

TrimResult trim(Simulation& sim, const InitialConditions& base, const TrimTarget& target, double start_time,
                std::span<const TrimVariable> first_guess)
{
    TrimProblem problem(sim, base, target, start_time);
    std::vector<BoundedUnknown> unknowns = problem.unknowns();
    for (const TrimVariable& g : first_guess)
        for (std::size_t j = 0; j < unknowns.size(); ++j)
            if (problem.variables()[j].name == g.name)
                unknowns[j].value = std::clamp(g.value, unknowns[j].min, unknowns[j].max);
    if (target.mode == TrimTarget::Mode::ground) {
        Eigen::VectorXd z(static_cast<Eigen::Index>(unknowns.size()));
        for (std::size_t j = 0; j < unknowns.size(); ++j)
            z[static_cast<Eigen::Index>(j)] = unknowns[j].value;
        problem.bracket_ground_height(z);
        for (std::size_t j = 0; j < unknowns.size(); ++j)
            unknowns[j].value = z[static_cast<Eigen::Index>(j)];
    }
    LmOptions options;
    options.tolerance = problem.tolerance();
    options.max_iterations = target.max_iterations;
    const auto residual = [&problem](const Eigen::VectorXd& z, Eigen::VectorXd& r) { return problem.residual(z, r); };
    // A control in a flat part of its range (a throttle below the manifold-pressure knee) gives the
    // Jacobian a zero column and the solve a false minimum: start again with every control at its
    // maximum, then at its minimum, and keep the best.
    LmReport rep = solve_bounded_lm(residual, unknowns, problem.residual_count(), options);
    int starts = 1, evaluations = rep.evaluations;
    for (const double fraction : {1.0, 0.0}) {
        if (rep.converged || target.controls.empty())
            break;
        for (std::size_t k = 0; k < target.controls.size(); ++k) {
            const TrimControl& c = target.controls[k];
            if (std::isfinite(c.max - c.min))
                unknowns[k].value = c.min + fraction * (c.max - c.min);
        }
        LmReport again = solve_bounded_lm(residual, unknowns, problem.residual_count(), options);
        ++starts;
        evaluations += again.evaluations;
        if (again.converged || again.r.cwiseAbs().maxCoeff() < rep.r.cwiseAbs().maxCoeff())
            rep = std::move(again);
    }

    TrimResult res;
    res.ok = rep.converged;
    res.iterations = rep.iterations;
    res.evaluations = evaluations;
    res.starts = starts;
    res.variables = problem.variables();
    for (std::size_t j = 0; j < res.variables.size(); ++j) {
        res.variables[j].value = rep.x[static_cast<Eigen::Index>(j)];
        res.variables[j].at_limit = rep.at_limit[j];
    }
    res.residuals = problem.residual_names();
    std::size_t worst = 0;
    for (std::size_t i = 0; i < res.residuals.size(); ++i) {
        res.residuals[i].value = rep.r[static_cast<Eigen::Index>(i)] / problem.residual_scale(static_cast<Eigen::Index>(i));
        if (std::abs(res.residuals[i].value) > std::abs(res.residuals[worst].value))
            worst = i;
    }
    res.residual = res.residuals.empty() ? 0.0 : std::abs(res.residuals[worst].value);

    const TrimFlight f = problem.flight(rep.x);
    res.initial = f.ic;
    res.inputs = problem.inputs(rep.x);
    res.unknowns = problem.unknowns_kind();
    res.airspeed = problem.airspeed();
    res.alpha = f.alpha;
    res.beta = f.beta;
    res.track = f.track;
    res.roll = f.ic.attitude.roll;
    res.pitch = f.ic.attitude.pitch;
    res.heading = f.ic.attitude.yaw;
    res.height = f.ic.position.h;
    res.turn_rate = f.turn_rate;
    res.climb_rate = -f.vel_ned.z();
    res.flight_path = std::atan2(-f.vel_ned.z(), std::hypot(f.vel_ned.x(), f.vel_ned.y()));
    if (target.mode == TrimTarget::Mode::ground)
        res.flight_path = 0.0;
    apply_trim(sim, res, start_time);

    const std::string limits = limits_text(res.variables);
    const std::string worst_text = res.residuals.empty()
                                       ? std::string("no residuals")
                                       : show(res.residuals[worst].value, res.residuals[worst].dim) + " (" +
                                             res.residuals[worst].name + ")";
    std::ostringstream msg;
    if (res.ok) {
        msg << trim_mode_name(target.mode) << " trim in " << res.iterations << " iterations";
        if (starts > 1)
            msg << " (from start " << starts << ")";
        msg << "; largest residual " << worst_text;
        if (!limits.empty())
            msg << "; at a limit: " << limits;
    } else {
        msg << "no " << trim_mode_name(target.mode) << " trim: " << rep.stop << "; the largest residual is "
            << worst_text << " after " << res.iterations << " iterations";
        if (starts > 1)
            msg << " (best of " << starts << " starts)";
        msg << "; ";
        msg << (limits.empty() ? std::string("no unknown is at its limit (the unknowns cannot balance this residual)")
                               : "at their limits: " + limits);
    }
    res.message = msg.str();
    return res;
}

} // namespace kestrel
