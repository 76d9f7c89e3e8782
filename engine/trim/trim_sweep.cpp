#include "trim/trim_sweep.h"

#include "io/number_format.h"
#include "sim/simulation.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace kestrel {
namespace {

constexpr const char* grammar = "NAME=FROM:TO:STEP, e.g. airspeed=0:150:10kt";

[[noreturn]] void bad(const std::string& why) { throw std::invalid_argument(why + " (expected " + grammar + ")"); }

std::string_view strip(std::string_view s)
{
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t'))
        s.remove_suffix(1);
    return s;
}

// One of FROM, TO, STEP: its number and its unit's text ("" when there is none).
struct Part {
    double number = 0.0;
    std::string unit;
};

Part read_part(std::string_view text, const char* which)
{
    text = strip(text);
    const char* first = text.data();
    const char* last = first + text.size();
    if (first != last && *first == '+')
        ++first;
    Part p;
    const auto [end, ec] = std::from_chars(first, last, p.number);
    if (ec != std::errc() || !std::isfinite(p.number))
        bad(std::string(which) + " '" + std::string(text) + "' is not a number");
    p.unit = std::string(strip(std::string_view(end, static_cast<std::size_t>(last - end))));
    return p;
}

struct Swept {
    TrimSweep::Quantity quantity;
    Dimension dim;
};

Swept swept_quantity(const std::string& name)
{
    using Q = TrimSweep::Quantity;
    if (name == "airspeed")
        return {Q::airspeed, dim::velocity};
    if (name == "calibrated_airspeed")
        return {Q::calibrated_airspeed, dim::velocity};
    if (name == "height")
        return {Q::height, dim::length};
    if (name == "climb_rate")
        return {Q::climb_rate, dim::velocity};
    bad("cannot sweep '" + name + "'; NAME is one of airspeed, calibrated_airspeed, height, climb_rate");
}

} // namespace

TrimSweep parse_trim_sweep(std::string_view text)
{
    const std::size_t eq = text.find('=');
    if (eq == std::string_view::npos)
        bad("'" + std::string(text) + "' has no '='");
    TrimSweep s;
    s.name = std::string(strip(text.substr(0, eq)));
    const Swept q = swept_quantity(s.name);
    s.quantity = q.quantity;

    const std::string_view range = text.substr(eq + 1);
    const std::size_t c1 = range.find(':'), c2 = c1 == std::string_view::npos ? c1 : range.find(':', c1 + 1);
    if (c2 == std::string_view::npos || range.find(':', c2 + 1) != std::string_view::npos)
        bad("'" + std::string(range) + "' is not FROM:TO:STEP");
    const Part from = read_part(range.substr(0, c1), "FROM");
    const Part to = read_part(range.substr(c1 + 1, c2 - c1 - 1), "TO");
    const Part step = read_part(range.substr(c2 + 1), "STEP");

    if (step.unit.empty())
        bad("STEP needs a unit of " + describe(q.dim) + " (FROM and TO take it when they have none)");
    const auto unit_of = [&](const std::string& unit, const char* which) {
        std::string why;
        const auto u = parse_unit(unit, &why);
        if (!u)
            bad(std::string(which) + ": " + why);
        if (!(u->dim == q.dim))
            bad(std::string(which) + "'s unit '" + unit + "' is not a unit of " + describe(q.dim) + ", as " +
                s.name + " needs");
        return *u;
    };
    s.unit = step.unit;
    s.to = unit_of(step.unit, "STEP");
    // FROM and TO in STEP's unit.
    const auto in_step_unit = [&](const Part& p, const char* which) {
        return p.unit.empty() ? p.number : from_si(to_si(p.number, unit_of(p.unit, which)), s.to);
    };
    const double a = in_step_unit(from, "FROM"), b = in_step_unit(to, "TO");
    if (!(step.number > 0.0))
        bad("STEP must be positive, got " + format_double(step.number));
    // As a batch's sweep counts its points: a last point within rounding of TO is TO.
    const double n = std::floor(std::abs(b - a) / step.number * (1.0 + 1e-12) + 1e-9);
    if (!(n + 1.0 <= static_cast<double>(max_sweep_points)))
        bad("the sweep has more than " + std::to_string(max_sweep_points) + " points");
    const double dir = b < a ? -1.0 : 1.0;
    for (double k = 0.0; k <= n; k += 1.0)
        s.values.push_back(a + dir * k * step.number);
    return s;
}

TrimTarget swept_target(const TrimTarget& target, TrimSweep::Quantity quantity, double value)
{
    TrimTarget t = target;
    switch (quantity) {
    case TrimSweep::Quantity::airspeed:
        t.airspeed = value;
        t.airspeed_kind = TrimTarget::Airspeed::true_airspeed;
        break;
    case TrimSweep::Quantity::calibrated_airspeed:
        t.airspeed = value;
        t.airspeed_kind = TrimTarget::Airspeed::calibrated;
        break;
    case TrimSweep::Quantity::height: t.height = value; break;
    case TrimSweep::Quantity::climb_rate: t.climb_rate = value; break;
    }
    return t;
}

std::string sweep_error(const TrimTarget& target, const TrimSweep& sweep)
{
    if (target.mode == TrimTarget::Mode::ground && sweep.quantity != TrimSweep::Quantity::height)
        return "a ground trim has no " + sweep.name + " to sweep";
    if (target.mode == TrimTarget::Mode::climb && sweep.quantity == TrimSweep::Quantity::climb_rate)
        return "a climb trim leaves the climb rate free; sweep climb_rate with mode=\"level\"";
    TrimTarget fixed = target;
    fixed.unknowns = sweep_unknowns(target, sweep);
    for (std::size_t i = 0; i < sweep.values.size(); ++i) {
        const std::string why = target_error(swept_target(fixed, sweep.quantity, sweep.si(i)));
        if (!why.empty())
            return sweep.name + " = " + format_double(sweep.values[i]) + " " + sweep.unit + ": " + why;
    }
    return "";
}

TrimTarget::Unknowns sweep_unknowns(const TrimTarget& target, const TrimSweep& sweep)
{
    using Unknowns = TrimTarget::Unknowns;
    if (target.unknowns != Unknowns::automatic)
        return target.unknowns;
    double slowest = target.airspeed;
    if (sweep.quantity == TrimSweep::Quantity::airspeed || sweep.quantity == TrimSweep::Quantity::calibrated_airspeed)
        for (std::size_t i = 0; i < sweep.values.size(); ++i)
            slowest = i == 0 ? sweep.si(i) : std::min(slowest, sweep.si(i));
    // A climb and the ground resolve as they always do; slowest stands for every point's airspeed.
    return resolved_unknowns(target, slowest);
}

std::vector<TrimSweepPoint> trim_sweep(Simulation& sim, const InitialConditions& base, const TrimTarget& target,
                                       const TrimSweep& sweep, const std::vector<SignalId>& signals,
                                       double start_time, const std::function<void(const TrimSweepPoint&)>& on_point)
{
    TrimTarget fixed = target;
    fixed.unknowns = sweep_unknowns(target, sweep);
    std::vector<TrimSweepPoint> points;
    std::vector<TrimVariable> last_solution; // of the last point that converged
    for (std::size_t i = 0; i < sweep.values.size(); ++i) {
        TrimSweepPoint p;
        p.value = sweep.values[i];
        const TrimTarget point = swept_target(fixed, sweep.quantity, sweep.si(i));
        try {
            p.result = trim(sim, base, point, start_time, last_solution);
            // A solve continued from a neighbour can stall where the script's own first guess does not
            // (a kink of a table or a limit between the two): then try that guess too.
            if (!p.result.ok && !last_solution.empty()) {
                TrimResult fresh = trim(sim, base, point, start_time, {});
                if (fresh.ok)
                    p.result = std::move(fresh);
            }
        } catch (const std::invalid_argument& e) {
            p.result = TrimResult{};
            p.result.message = e.what();
        }
        if (p.result.ok)
            last_solution = p.result.variables;
        if (!p.result.variables.empty())
            for (SignalId id : signals)
                p.signals.push_back(sim.signal(id));
        points.push_back(std::move(p));
        if (on_point)
            on_point(points.back());
    }
    return points;
}

} // namespace kestrel
