// kestrel trim: load a script, trim its aircraft as its <trim> element asks, and print the controls,
// the attitude, the residuals and the iterations. Optionally fly the trimmed state with no input, or
// sweep the trim over one of its attributes into a CSV (trim_sweep.h).
#include "commands.h"

#include "cli_args.h"
#include "trim_sweep.h"

#include "script/scenario.h"
#include "sim/simulation.h"
#include "trim/trim.h"
#include "xml/error.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <optional>

namespace {

namespace fs = std::filesystem;
constexpr double ft = 0.3048;
constexpr double kt = 1852.0 / 3600.0;
constexpr double deg = std::numbers::pi / 180.0;

constexpr const char* usage_line = "usage: kestrel trim SCRIPT [--fly SECONDS | --sweep NAME=FROM:TO:STEP -o FILE.csv]\n";
constexpr const char* usage_text =
    "usage: kestrel trim SCRIPT [--fly SECONDS | --sweep NAME=FROM:TO:STEP -o FILE.csv]\n"
    "  trims the script's aircraft as its <trim> element asks (schemas/trim.md) and prints the controls,\n"
    "  attitude, residuals and iterations.\n"
    "  --fly SECONDS  then flies the trimmed state with no input and prints how far height, yaw and\n"
    "                 airspeed wander.\n"
    "  --sweep NAME=FROM:TO:STEP\n"
    "                 trims at every point of a sweep of one <trim> attribute instead, each point from the\n"
    "                 last converged one: NAME is airspeed, calibrated_airspeed, height or climb_rate;\n"
    "                 FROM, TO and STEP are quantities, and FROM and TO without a unit take STEP's:\n"
    "                 airspeed=0:150:10kt, height=0ft:8000ft:1000ft. STEP > 0; TO < FROM sweeps down.\n"
    "  -o FILE.csv    the sweep's CSV, written whole at the end: one row per point with the swept value,\n"
    "                 ok, iterations, the largest residual, every trim variable (angles in deg), alpha,\n"
    "                 beta, flight path, climb rate and the columns of the script's first <output>.\n"
    "exit status: 0 trimmed, 1 a load error, 2 a usage error, 3 no trim (a sweep: any point, after\n"
    "writing every point)\n";

void load(const fs::path& script, kestrel::Scenario& scenario, std::optional<kestrel::TrimTarget>& target)
{
    scenario = kestrel::load_scenario(script);
    target = scenario.trim;
}

std::string show(double v, const kestrel::Dimension& d)
{
    char text[64];
    if (d == kestrel::dim::angle)
        std::snprintf(text, sizeof text, "%.4f deg", v / deg);
    else if (d == kestrel::dim::angular_velocity)
        std::snprintf(text, sizeof text, "%.4f deg/s", v / deg);
    else {
        const std::string unit = kestrel::si_unit_name(d);
        std::snprintf(text, sizeof text, "%.6g%s%s", v, unit == "1" ? "" : " ", unit == "1" ? "" : unit.c_str());
    }
    return text;
}

void print(const kestrel::Scenario& s, const kestrel::TrimTarget& t, const kestrel::TrimResult& r, kestrel::Simulation& sim)
{
    const auto& c = sim.vehicle().core;
    std::printf("script     %s\n           %s\n", s.file.string().c_str(), s.name.c_str());
    std::printf("vehicle    %s (%s)\n", sim.vehicle().name.c_str(), sim.vehicle().file.string().c_str());
    std::printf("trim       %s%s%s\n", kestrel::trim_mode_name(t.mode),
                r.unknowns == kestrel::TrimTarget::Unknowns::attitude ? ", attitude unknowns" : "",
                r.ok ? "" : "  (FAILED)");
    std::printf("           %d iterations, %d evaluations, largest residual %.3g\n", r.iterations, r.evaluations,
                r.residual);
    std::printf("unknowns\n");
    for (const auto& v : r.variables)
        std::printf("  %-34s %-22s [%s, %s]%s\n", v.name.c_str(), show(v.value, v.dim).c_str(),
                    show(v.min, v.dim).c_str(), show(v.max, v.dim).c_str(),
                    v.at_limit < 0 ? "  AT MINIMUM" : v.at_limit > 0 ? "  AT MAXIMUM" : "");
    for (const auto& in : t.settings)
        std::printf("  %-34s %-22s (set)\n", sim.vehicle().signals.info(in.signal).name.c_str(),
                    show(in.value, sim.vehicle().signals.info(in.signal).dim).c_str());
    sim.refresh_derived();
    std::printf("flight     height %.2f ft  true airspeed %.3f kt  calibrated %.3f kt\n", r.height / ft,
                r.airspeed / kt, sim.signal(c.calibrated_airspeed) / kt);
    std::printf("           alpha %.4f  beta %.4f  roll %.4f  pitch %.4f  heading %.4f deg\n", r.alpha / deg,
                r.beta / deg, r.roll / deg, r.pitch / deg, r.heading / deg);
    std::printf("           climb rate %.2f ft/min  flight path %.4f deg  turn rate %.4f deg/s\n",
                r.climb_rate / ft * 60.0, r.flight_path / deg, r.turn_rate / deg);
    std::printf("residuals\n");
    for (const auto& e : r.residuals)
        std::printf("  %-34s %s\n", e.name.c_str(), show(e.value, e.dim).c_str());
}

// Flies the trimmed state with no input and prints how far it wandered.
bool fly(kestrel::Simulation& sim, double seconds)
{
    const auto& c = sim.vehicle().core;
    const double h0 = sim.signal(c.height), psi0 = sim.signal(c.yaw), v0 = sim.signal(c.true_airspeed);
    double dh = 0, dpsi = 0, dv = 0;
    for (long i = 0, n = std::lround(seconds / sim.step_size()); i < n; ++i) {
        if (!sim.step()) {
            std::cerr << "kestrel trim: the flight stopped: " << sim.failure() << "\n";
            return false;
        }
        dh = std::max(dh, std::abs(sim.signal(c.height) - h0));
        dpsi = std::max(dpsi, std::abs(std::remainder(sim.signal(c.yaw) - psi0, 2.0 * std::numbers::pi)));
        dv = std::max(dv, std::abs(sim.signal(c.true_airspeed) - v0));
    }
    std::printf("flown      %.1f s with no input: height within %.3g ft, yaw within %.3g deg, airspeed within %.3g kt\n",
                seconds, dh / ft, dpsi / deg, dv / kt);
    return true;
}

} // namespace

int command_trim(const std::vector<std::string>& args)
{
    std::string script, out;
    std::optional<kestrel::TrimSweep> sweep;
    double fly_seconds = 0.0;
    try {
        kestrel::ArgReader r(args);
        while (r.next()) {
            const std::string& arg = r.arg();
            if (arg == "--help" || arg == "-h") {
                std::cout << usage_text;
                return 0;
            } else if (arg == "--fly") {
                const auto v = kestrel::parse_number(r.value());
                if (!v || !(*v > 0.0) || *v > 1e6)
                    throw kestrel::UsageError("--fly needs a positive number of seconds");
                fly_seconds = *v;
            } else if (arg == "--sweep") {
                if (sweep)
                    throw kestrel::UsageError("one --sweep at a time");
                try {
                    sweep = kestrel::parse_trim_sweep(r.value());
                } catch (const std::invalid_argument& e) {
                    throw kestrel::UsageError(std::string("--sweep: ") + e.what());
                }
            } else if (arg == "-o" || arg == "--out") {
                out = r.value();
            } else if (r.is_option()) {
                throw kestrel::UsageError("unknown option '" + r.given() + "'");
            } else if (script.empty()) {
                script = arg;
            } else {
                throw kestrel::UsageError("more than one script given");
            }
        }
        if (script.empty())
            throw kestrel::UsageError("no script given");
        if (sweep && fly_seconds > 0.0)
            throw kestrel::UsageError("--sweep and --fly do not go together: fly one trim at a time");
        if (sweep && out.empty())
            throw kestrel::UsageError("--sweep needs -o FILE.csv");
        if (!sweep && !out.empty())
            throw kestrel::UsageError("-o is for the CSV of a --sweep");
        if (!out.empty() && fs::path(out).extension() != ".csv")
            throw kestrel::UsageError("-o " + out + ": the sweep's output must end in .csv");
    } catch (const kestrel::UsageError& e) {
        std::cerr << "kestrel trim: " << e.what() << "\n" << usage_line;
        return 2;
    }

    kestrel::Scenario scenario;
    std::optional<kestrel::TrimTarget> target;
    try {
        load(script, scenario, target);
    } catch (const kestrel::LoadError& e) {
        std::cerr << e.what() << "\n";
        return 1;
    }
    if (!target) {
        std::cerr << script << ": error: the script has no <trim> element (see schemas/trim.md)\n";
        return 1;
    }
    if (sweep)
        return run_trim_sweep(scenario, *target, *sweep, out);
    kestrel::Simulation sim(scenario.vehicle, scenario.environment, scenario.step);
    kestrel::TrimResult result;
    try {
        result = kestrel::trim(sim, scenario.initial, *target, scenario.start_time);
    } catch (const std::invalid_argument& e) {
        std::cerr << script << ": error: " << e.what() << "\n";
        return 1;
    }
    print(scenario, *target, result, sim);
    if (!result.ok) {
        std::cerr << script << ": error: " << result.message << "\n";
        return 3;
    }
    if (fly_seconds > 0.0 && !fly(sim, fly_seconds))
        return 3;
    return 0;
}
