// kestrel trim --sweep: the rows of the sweep CSV and the command around them.
#include "trim_sweep.h"

#include "io/number_format.h"
#include "io/output_file.h"
#include "sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace {

namespace fs = std::filesystem;
using kestrel::TrimSweepPoint;
using kestrel::TrimVariable;

constexpr double deg = std::numbers::pi / 180.0;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// How a trim variable is written: angles in deg, the turn rate in deg/s, other angular velocities
// (shaft and rotor speeds) in rpm, anything else in SI.
struct Shown {
    std::string unit; // "" for a dimensionless value
    double scale = 1.0; // SI per shown unit
};

Shown shown(const TrimVariable& v)
{
    if (v.dim == kestrel::dim::angle)
        return {"deg", deg};
    if (v.dim == kestrel::dim::angular_velocity)
        return v.name.rfind("attitude/", 0) == 0 ? Shown{"deg/s", deg} : Shown{"rpm", std::numbers::pi / 30.0};
    const std::string si = kestrel::si_unit_name(v.dim);
    return {si == "1" ? "" : si, 1.0};
}

std::string header(const std::string& name, const std::string& unit)
{
    return unit.empty() ? name : name + " [" + unit + "]";
}

// Every trim variable of the points, in their order: a hover point has no track, the next points do.
std::vector<TrimVariable> variable_columns(const std::vector<TrimSweepPoint>& points)
{
    std::vector<TrimVariable> columns;
    for (const auto& p : points) {
        std::size_t at = 0;
        for (const auto& v : p.result.variables) {
            const auto it = std::find_if(columns.begin(), columns.end(), [&](const TrimVariable& c) { return c.name == v.name; });
            if (it == columns.end())
                columns.insert(columns.begin() + static_cast<std::ptrdiff_t>(at++), v);
            else
                at = static_cast<std::size_t>(it - columns.begin()) + 1;
        }
    }
    return columns;
}

// The reported flight, whatever the unknowns: name, unit, SI per unit, value.
struct Reported {
    const char* name;
    const char* unit;
    double scale;
    double (*of)(const kestrel::TrimResult&);
};
const Reported reported[] = {
    {"true airspeed", "m/s", 1.0, [](const kestrel::TrimResult& r) { return r.airspeed; }},
    {"alpha", "deg", deg, [](const kestrel::TrimResult& r) { return r.alpha; }},
    {"beta", "deg", deg, [](const kestrel::TrimResult& r) { return r.beta; }},
    {"flight path", "deg", deg, [](const kestrel::TrimResult& r) { return r.flight_path; }},
    {"climb rate", "m/s", 1.0, [](const kestrel::TrimResult& r) { return r.climb_rate; }},
};

void add(std::string& text, double v)
{
    char buffer[kestrel::format_double_room + 1];
    if (text.back() != '\n')
        text += ',';
    text.append(buffer, kestrel::format_double(buffer, v + 0.0)); // + 0.0: no "-0" for a level flight path
}

struct Csv {
    std::string text;
    std::vector<std::string> notes; // output columns left out
};

// The sweep CSV: swept value, ok, iterations, residual, the trim variables, the reported flight, then
// the columns of the script's first <output>. A point that did not trim has NaN past its residual.
Csv sweep_csv(const kestrel::Scenario& s, const kestrel::TrimSweep& sweep, const std::vector<TrimSweepPoint>& points)
{
    const std::vector<TrimVariable> vars = variable_columns(points);
    std::vector<std::string> head = {header(sweep.name, sweep.unit), "ok", "iterations", "residual"};
    for (const auto& v : vars)
        head.push_back(header(v.name, shown(v).unit));
    for (const auto& r : reported)
        head.push_back(header(r.name, r.unit));
    // An output column named like a column already there (a control the output also lists) is written once.
    Csv csv;
    std::vector<std::size_t> outputs;
    const std::vector<kestrel::OutputColumn> none;
    const auto& columns = s.outputs.empty() ? none : s.outputs.front().columns;
    for (std::size_t k = 0; k < columns.size(); ++k) {
        if (std::find(head.begin(), head.end(), columns[k].header) != head.end()) {
            csv.notes.push_back(columns[k].header);
            continue;
        }
        head.push_back(columns[k].header);
        outputs.push_back(k);
    }
    for (std::size_t i = 0; i < head.size(); ++i)
        csv.text += (i ? "," : "") + head[i];
    csv.text += '\n';

    for (const auto& p : points) {
        const kestrel::TrimResult& r = p.result;
        const bool ok = r.ok;
        csv.text += kestrel::format_double(p.value);
        add(csv.text, ok ? 1.0 : 0.0);
        add(csv.text, r.iterations);
        add(csv.text, r.variables.empty() ? nan : r.residual);
        for (const auto& v : vars) {
            const auto it = std::find_if(r.variables.begin(), r.variables.end(), [&](const TrimVariable& x) { return x.name == v.name; });
            add(csv.text, ok && it != r.variables.end() ? it->value / shown(v).scale : nan);
        }
        for (const auto& rep : reported)
            add(csv.text, ok ? rep.of(r) / rep.scale : nan);
        for (std::size_t k : outputs)
            add(csv.text, ok ? kestrel::from_si(p.signals[k], columns[k].unit) : nan);
        csv.text += '\n';
    }
    return csv;
}

std::string point_name(const kestrel::TrimSweep& sweep, double value)
{
    return sweep.name + " = " + kestrel::format_double(value) + " " + sweep.unit;
}

} // namespace

int run_trim_sweep(const kestrel::Scenario& s, const kestrel::TrimTarget& target, const kestrel::TrimSweep& sweep,
                   const fs::path& out)
{
    std::error_code ec;
    for (const fs::path& input : {s.file, s.vehicle->file})
        if (fs::equivalent(out, input, ec) || fs::equivalent(kestrel::partial_path(out), input, ec)) {
            std::cerr << "kestrel trim: -o " << out.string() << " would overwrite the input " << input.string() << "\n";
            return 2;
        }
    if (const std::string why = kestrel::sweep_error(target, sweep); !why.empty()) {
        std::cerr << "kestrel trim: --sweep: " << why << "\n";
        return 2;
    }

    const std::vector<kestrel::OutputColumn> none;
    const auto& columns = s.outputs.empty() ? none : s.outputs.front().columns;
    std::vector<kestrel::SignalId> signals;
    for (const auto& c : columns)
        signals.push_back(c.signal);
    std::printf("script     %s\n           %s\n", s.file.string().c_str(), s.name.c_str());
    std::printf("sweep      %s from %s to %s %s, %zu points, %s trim, unknowns %s\n", sweep.name.c_str(),
                kestrel::format_double(sweep.values.front()).c_str(), kestrel::format_double(sweep.values.back()).c_str(),
                sweep.unit.c_str(), sweep.values.size(), kestrel::trim_mode_name(target.mode),
                kestrel::trim_unknowns_name(kestrel::sweep_unknowns(target, sweep)));
    std::fflush(stdout);
    kestrel::Simulation sim(s.vehicle, s.environment, s.step);
    const auto points = kestrel::trim_sweep(sim, s.initial, target, sweep, signals, s.start_time, [&](const TrimSweepPoint& p) {
        if (p.result.ok)
            std::printf("  %-28s trimmed in %d iterations, largest residual %.3g\n", point_name(sweep, p.value).c_str(),
                        p.result.iterations, p.result.residual);
        else
            std::printf("  %-28s FAILED\n", point_name(sweep, p.value).c_str());
        std::fflush(stdout);
    });

    const Csv csv = sweep_csv(s, sweep, points);
    for (const auto& h : csv.notes)
        std::cerr << "kestrel trim: note: the output column '" << h << "' is already a column of the sweep; written once\n";
    try {
        kestrel::write_atomic(out, csv.text);
    } catch (const std::runtime_error& e) {
        std::cerr << e.what() << "\n";
        return 1;
    }
    const auto failed = std::count_if(points.begin(), points.end(), [](const TrimSweepPoint& p) { return !p.result.ok; });
    std::printf("wrote      %s (%zu points, %td failed)\n", out.string().c_str(), points.size(), failed);
    if (failed == 0)
        return 0;
    std::cerr << s.file.string() << ": error: " << failed << " of " << points.size() << " sweep points did not trim:\n";
    for (const auto& p : points)
        if (!p.result.ok)
            std::cerr << "  " << point_name(sweep, p.value) << ": " << p.result.message << "\n";
    return 3;
}
