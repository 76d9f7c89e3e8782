#include "components/registry.h"
#include "earth/geodetic.h"
#include "script/scenario.h"
#include "script/event_reader.h"
#include "script/trim_reader.h"
#include "script/world_reader.h"
#include "xml/diagnostics.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>

namespace kestrel {
namespace {

// More steps than this is a mistake in the script (a run of 1e12 steps takes days), and beyond 2^53
// the step count would no longer be exact in a double.
constexpr double max_steps = 1e12;
// A step above this many times the vehicle's largest stable step (Vehicle::max_step) is refused.
constexpr double step_limit_factor = 4.0;

std::string number(double v)
{
    std::ostringstream out;
    out << v;
    return out.str();
}

std::uint64_t whole_steps(const XmlNode& where, const char* what, double duration, double step)
{
    const double n = duration / step;
    if (!(n <= max_steps))
        where.fail(std::string(what) + " is " + number(n) + " steps of " + number(step) +
                   " s, more than the limit of 1e12");
    const double rounded = std::round(n);
    if (std::abs(n - rounded) > 1e-6 * std::max(1.0, rounded))
        where.fail(std::string(what) + " (" + number(duration) + " s) is not a whole number of steps of " +
                   number(step) + " s");
    return static_cast<std::uint64_t>(rounded);
}

void read_state_values(const XmlNode& node, const Vehicle& vehicle, InitialConditions& ic)
{
    for (const auto& st : node.children("state")) {
        const std::size_t index = component_state_index(vehicle, st, st.required_attribute("name"));
        ic.state_values.emplace_back(index, st.quantity(vehicle.component_state_info[index].dim));
    }
}

InitialConditions read_initial(const XmlNode& node)
{
    InitialConditions ic;
    ic.position.lat = node.optional_child_quantity("latitude", dim::angle).value_or(0.0);
    ic.position.lon = node.optional_child_quantity("longitude", dim::angle).value_or(0.0);
    ic.position.h = node.optional_child_quantity("height", dim::length).value_or(0.0);
    if (std::abs(ic.position.lat) > std::numbers::pi / 2 + 1e-12)
        node.required_child("latitude").fail("latitude must lie within ±90°");
    if (std::abs(ic.position.lon) > 2.0 * std::numbers::pi + 1e-12)
        node.required_child("longitude").fail("longitude must lie within ±360°");
    // Below -10 km the geodetic solution and the atmosphere have no meaning for a flying vehicle.
    if (ic.position.h < min_file_height)
        node.required_child("height").fail("height must be at least -10 km");
    if (ic.position.h > max_file_height)
        node.required_child("height").fail("height must be at most 1000 km");

    if (auto att = node.child("attitude")) {
        const auto unit = att->attribute("unit");
        const char* u = unit ? unit->c_str() : nullptr;
        ic.attitude.roll = att->optional_child_quantity("roll", dim::angle, u).value_or(0.0);
        ic.attitude.pitch = att->optional_child_quantity("pitch", dim::angle, u).value_or(0.0);
        ic.attitude.yaw = att->optional_child_quantity("yaw", dim::angle, u).value_or(0.0);
    }

    const auto velocity = node.child("velocity");
    const auto airspeed = node.child("true_airspeed");
    if (velocity && airspeed)
        node.fail("give either <velocity> (relative to the Earth, NED) or <true_airspeed>, not both");
    if (velocity) {
        velocity->choice_attribute("frame", {"ned"}, "ned");
        ic.vel_ned = velocity->vector3(dim::velocity);
    }
    if (airspeed) {
        ic.velocity_kind = InitialConditions::VelocityKind::airspeed;
        ic.true_airspeed = airspeed->quantity(dim::velocity);
        if (ic.true_airspeed < 0.0)
            airspeed->fail("true airspeed must not be negative");
        ic.heading = node.optional_child_quantity("heading", dim::angle);
    } else if (node.child("heading")) {
        node.required_child("heading").fail("<heading> goes with <true_airspeed>");
    }

    if (auto rates = node.child("rates")) {
        ic.rates_inertial = rates->choice_attribute("frame", {"inertial", "earth"}, nullptr) == "inertial";
        ic.rates_bas = rates->vector3(dim::angular_velocity);
    }
    return ic;
}

SignalId resolve(const XmlNode& where, const Vehicle& vehicle, const std::string& name)
{
    const auto id = vehicle.signals.find(name);
    if (!id)
        fail_unknown_name(where, name, unknown_signal_message(vehicle.signals, name));
    return *id;
}

OutputSpec read_output(const XmlNode& node, const Vehicle& vehicle, double step)
{
    OutputSpec out;
    out.line = node.line();
    out.file = node.required_attribute("file");
    const std::filesystem::path file(out.file);
    if (file.empty() || file.is_absolute() ||
        std::any_of(file.begin(), file.end(), [](const auto& part) { return part == ".."; }))
        node.fail("output file '" + out.file + "' must be a relative path inside the output folder (no '..')");
    if (file.extension() != ".csv")
        node.fail("output file '" + out.file + "' must end in .csv");
    if (file.stem().extension() == ".partial")
        node.fail("output file '" + out.file + "' may not end in .partial.csv: that name is kept for unfinished output");
    out.file = file.lexically_normal().string();

    double period = step;
    if (node.attribute("rate") && node.attribute("period"))
        node.fail("give either rate or period, not both");
    if (node.attribute("rate")) {
        const double rate = node.attribute_quantity("rate", dim::frequency);
        if (!(rate > 0.0))
            node.fail("rate must be positive");
        period = 1.0 / rate;
    } else if (node.attribute("period")) {
        period = node.attribute_quantity("period", dim::time);
    }
    if (!(period > 0.0))
        node.fail("the output period must be positive");
    if (period < step * (1.0 - 1e-9))
        node.fail("the output period is shorter than the step");
    out.every_steps = whole_steps(node, "the output period", period, step);

    for (const auto& c : node.children("column")) {
        OutputColumn col;
        const std::string name = c.required_attribute("signal");
        col.signal = resolve(c, vehicle, name);
        const SignalInfo& info = vehicle.signals.info(col.signal);
        const auto unit = c.attribute("unit");
        col.unit = Unit{1.0, 0.0, info.dim};
        if (unit) {
            std::string why;
            const auto u = parse_unit(*unit, &why);
            if (!u)
                c.fail(why);
            if (!(u->dim == info.dim))
                c.fail("unit '" + *unit + "' is a unit of " + describe(u->dim) + " but signal '" + name + "' is a " +
                       describe(info.dim));
            col.unit = *u;
        }
        col.header = c.attribute("header").value_or(unit ? name + " [" + *unit + "]" : name);
        if (col.header.find_first_of(",\"\r\n") != std::string::npos)
            c.fail("header '" + col.header + "' may not contain a comma, a quote or a line break");
        out.columns.push_back(std::move(col));
    }
    if (out.columns.empty())
        node.fail("an <output> needs at least one <column signal=\"…\"/>");
    for (std::size_t i = 0; i < out.columns.size(); ++i) {
        if (out.columns[i].header.empty())
            node.children("column")[i].fail("empty header");
        for (std::size_t j = 0; j < i; ++j)
            if (out.columns[j].header == out.columns[i].header)
                node.children("column")[i].fail("header '" + out.columns[i].header + "' is used by another column of this output");
    }
    return out;
}

// An element that needs what failed to load (with a collector: the script's aircraft, its <run>) is
// left out, a skipped check.
bool left_out(bool available, Diagnostics* diag, const XmlNode& element)
{
    if (!available)
        diag->skip(element);
    return !available;
}

// With `diag`, each top-level element, <event>, <variable> and <output> is read on its own
// (xml/diagnostics.h); without, the first error is thrown.
Scenario read_script(const std::filesystem::path& path, const Registry& registry, Diagnostics* diag,
                     const ScenarioEdits& edits)
{
    XmlDocument doc(path, edits.script);
    XmlNode root = doc.root("script");
    Scenario s;
    s.file = path;
    s.name = root.attribute("name").value_or(path.stem().string());
    recover_child(diag, root, "description", [&] {
        if (auto d = root.child("description"))
            d->accept_subtree();
    });

    recover_child(diag, root, "aircraft", [&] {
        const auto aircraft = root.required_child("aircraft");
        // The error_code forms: a name the file system refuses (too long, say) is bad input, not a crash.
        std::error_code ec;
        const std::filesystem::path named = path.parent_path() / aircraft.required_attribute("file");
        const std::filesystem::path aircraft_file = std::filesystem::weakly_canonical(named, ec);
        if (ec)
            aircraft.fail("cannot resolve the aircraft file '" + named.string().substr(0, 200) + "': " + ec.message());
        if (!std::filesystem::exists(aircraft_file, ec))
            aircraft.fail("aircraft file '" + aircraft_file.string() + "' does not exist (paths are relative to the script)");
        if (!std::filesystem::is_regular_file(aircraft_file, ec))
            aircraft.fail("aircraft file '" + aircraft_file.string() + "' is not a regular file");
        s.notes.push_back("aircraft: " + aircraft_file.string());
        Diagnostics nested; // the aircraft's own errors, listed at this element
        s.vehicle = diag           ? load_vehicle(aircraft_file, registry, nested)
                  : edits.vehicle ? edits.vehicle(aircraft_file)
                                  : load_vehicle(aircraft_file, registry, edits.aircraft);
        if (diag)
            diag->merge(nested, aircraft.line());
    });

    recover_child(diag, root, "planet", [&] { s.environment.planet = read_planet(root.child("planet")); });
    recover_child(diag, root, "atmosphere",
                  [&] { s.environment.atmosphere = read_atmosphere(root.child("atmosphere")); });
    recover_child(diag, root, "wind", [&] { s.environment.wind = read_wind(root.child("wind")); });
    recover_child(diag, root, "initial", [&] {
        const auto initial = root.required_child("initial");
        s.initial = read_initial(initial);
        if (s.vehicle)
            read_state_values(initial, *s.vehicle, s.initial);
        else
            for (const auto& st : initial.children("state"))
                diag->skip(st);
    });
    recover_child(diag, root, "trim", [&] {
        if (auto t = root.child("trim"); t && !left_out(s.vehicle != nullptr, diag, *t))
            s.trim = read_trim(*t, *s.vehicle);
    });
    recover_child(diag, root, "random", [&] {
        if (auto r = root.child("random")) {
            const std::string text = r->required_attribute("seed");
            const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), s.random_seed);
            if (ec != std::errc() || end != text.data() + text.size() || s.random_seed >= (1ull << 53))
                r->fail("attribute 'seed' = '" + text + "' must be a whole number from 0 to 2^53");
        }
    });
    recover_child(diag, root, "ground", [&] {
        if (auto ground = root.child("ground")) {
            if (ground->attribute("elevation"))
                s.environment.ground.elevation = ground->attribute_quantity("elevation", dim::length);
            const double elevation = s.environment.ground.elevation;
            if (!(elevation >= min_file_height && elevation <= max_file_height))
                ground->fail("elevation must lie within -10 km … 1000 km");
            if (ground->attribute("slope")) {
                s.environment.ground.slope = ground->attribute_quantity("slope", dim::angle);
                if (!(std::abs(s.environment.ground.slope) < 0.5))
                    ground->fail("slope must be below about 28° (0.5 rad)");
            }
            if (ground->attribute("downhill"))
                s.environment.ground.downhill = ground->attribute_quantity("downhill", dim::angle);
            if (const auto surface = ground->attribute("surface")) {
                const Surface* found = find_surface(*surface);
                if (!found) {
                    std::string known;
                    for (const auto& k : known_surfaces())
                        known += (known.empty() ? "" : ", ") + k.name;
                    ground->fail("unknown surface '" + *surface + "'; known surfaces: " + known);
                }
                s.environment.ground.surface = *found;
            }
        }
    });

    double end = 0.0;
    const bool run_read = recover_child(diag, root, "run", [&] {
        const auto run = root.required_child("run");
        s.step = run.attribute_quantity("step", dim::time);
        if (!(s.step > 0.0))
            run.fail("step must be positive, got " + run.required_attribute("step"));
        s.start_time = run.attribute("start") ? run.attribute_quantity("start", dim::time) : 0.0;
        end = run.attribute_quantity("end", dim::time);
        if (!(end > s.start_time))
            run.fail("end (" + run.required_attribute("end") + ") must come after the start");
        s.step_count = whole_steps(run, "the run from start to end", end - s.start_time, s.step);
        // Past a few times the stated bound RK4 diverges for certain: an error, not a flight that
        // ends in a "crash" of numbers.
        if (s.vehicle && s.step > step_limit_factor * s.vehicle->max_step)
            run.fail("the step, " + number(s.step) + " s, is more than " + number(step_limit_factor) +
                     " times the largest stable step of this aircraft, " + number(s.vehicle->max_step) + " s (" +
                     s.vehicle->max_step_reason + "): the flight would diverge; take a step of at most " +
                     number(s.vehicle->max_step) + " s");
        if (s.vehicle && s.step > s.vehicle->max_step)
            s.notes.push_back(run.file() + ":" + std::to_string(run.line()) + ": warning: " + run.path() + ": the step, " +
                              number(s.step) + " s, is above the largest stable step of this aircraft, " +
                              number(s.vehicle->max_step) + " s (" + s.vehicle->max_step_reason +
                              "): the flight may oscillate or diverge");
    });

    if (s.vehicle)
        s.variables = read_variables(root, *s.vehicle, diag);
    else
        for (const auto& v : root.children("variable"))
            diag->skip(v);
    for (const auto& e : root.children("event")) {
        if (!left_out(s.vehicle != nullptr, diag, e))
            recover_element(diag, e, [&] {
                s.events.push_back(read_event(e, *s.vehicle, s.variables));
                const auto& t = s.events.back().time;
                if (t && !run_read)
                    diag->skip(); // its time against the run
                else if (t && (*t > end + 0.5 * s.step || *t < s.start_time - 0.5 * s.step))
                    e.fail("event time " + e.required_attribute("time") + " lies outside the run (" + number(s.start_time) +
                           " s to " + number(end) + " s)");
                const EventSpec& ev = s.events.back();
                const double earliest = (t ? *t : s.start_time) + ev.delay;
                if (run_read && ev.delay > 0.0 && earliest > end + 0.5 * s.step)
                    s.notes.push_back(e.file() + ":" + std::to_string(e.line()) + ": warning: " + e.path() +
                                      ": its actions come " + number(ev.delay) + " s after its trigger, at t = " +
                                      number(earliest) + " s at the earliest, after the run's end (" + number(end) +
                                      " s): they never happen");
            });
    }
    recover_child(diag, root, "limits", [&] {
        if (auto l = root.child("limits")) {
            const std::string action = l->choice_attribute("action", {"end", "fail", "continue"}, "end");
            s.on_limit = action == "end" ? LimitAction::end : action == "fail" ? LimitAction::fail : LimitAction::carry_on;
            if (s.vehicle && s.vehicle->limits.empty())
                s.notes.push_back("note: the script sets <limits action=\"" + action + "\"> but the aircraft " +
                                  s.vehicle->file.string() + " has no <limits>");
        }
    });
    recover_child(diag, root, "end", [&] {
        if (auto e = root.child("end"); e && !left_out(s.vehicle != nullptr, diag, *e))
            s.end_when = read_condition(*e, "when", make_resolver(*s.vehicle, s.variables));
    });
    for (const auto& o : root.children("output")) {
        if (!left_out(s.vehicle && run_read, diag, o))
            recover_element(diag, o, [&] {
                s.outputs.push_back(read_output(o, *s.vehicle, s.step));
                for (std::size_t i = 0; i + 1 < s.outputs.size(); ++i) {
                    const std::string& a = s.outputs[i].file;
                    const std::string& b = s.outputs.back().file;
                    if (a == b)
                        o.fail("two outputs write '" + b + "'");
                    // A file cannot also be a folder: found here, not after the whole run.
                    if (b.rfind(a + "/", 0) == 0 || a.rfind(b + "/", 0) == 0)
                        o.fail("output '" + b + "' and output '" + a + "' clash: one would be a folder holding the other");
                }
            });
    }
    if (diag)
        doc.check_all_used(*diag);
    else
        doc.check_all_used();
    return s;
}

} // namespace

Scenario load_scenario(const std::filesystem::path& path, const Registry& registry)
{
    return read_script(path, registry, nullptr, ScenarioEdits{});
}

Scenario load_scenario(const std::filesystem::path& path, const Registry& registry, const ScenarioEdits& edits)
{
    return read_script(path, registry, nullptr, edits);
}

Scenario load_scenario(const std::filesystem::path& path, const Registry& registry, Diagnostics& diagnostics)
{
    try {
        return read_script(path, registry, &diagnostics, ScenarioEdits{});
    } catch (const LoadError& e) { // the file, its XML or its root: nothing more can be read
        diagnostics.add(e);
        return Scenario{};
    }
}

Scenario load_scenario(const std::filesystem::path& path)
{
    Registry registry;
    register_builtin_components(registry);
    return load_scenario(path, registry);
}

} // namespace kestrel
