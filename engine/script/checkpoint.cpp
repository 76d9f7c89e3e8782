#include "script/checkpoint.h"

#include "io/record_io.h"
#include "xml/error.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace kestrel {
namespace {

constexpr std::uint64_t format_version = 2; // 2: sim.held
constexpr std::size_t motion_fields = 7;

void fnv(std::uint64_t& h, std::string_view bytes)
{
    for (char c : bytes) {
        h ^= static_cast<unsigned char>(c);
        h *= 0x100000001B3ull;
    }
    h ^= 0xFF; // separates one string from the next
    h *= 0x100000001B3ull;
}

std::string file_text(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

RecordReader& header(RecordReader& in, Checkpoint& c)
{
    const auto version = in.integer("kestrel-checkpoint");
    if (version != format_version)
        in.fail("kestrel-checkpoint", "format version " + std::to_string(version) + " is not this Kestrel's (" +
                                          std::to_string(format_version) + ")");
    c.script = in.text("script");
    c.time = in.doubles("time", 1)[0];
    c.fingerprint = in.integer("fingerprint");
    return in;
}

} // namespace

std::uint64_t scenario_fingerprint(const Scenario& s)
{
    std::uint64_t h = 0xCBF29CE484222325ull;
    fnv(h, file_text(s.file));
    fnv(h, file_text(s.vehicle->file));
    for (SignalId id = 0; id < s.vehicle->signals.size(); ++id)
        fnv(h, s.vehicle->signals.info(id).name);
    for (const auto& st : s.vehicle->component_state_info)
        fnv(h, st.name);
    for (const auto& d : s.vehicle->discrete_names)
        fnv(h, d);
    return h;
}

void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c)
{
    std::ostringstream text;
    RecordWriter out(text);
    out.integer("kestrel-checkpoint", format_version);
    out.text("script", c.script.string());
    out.doubles("time", &c.time, 1);
    out.integer("fingerprint", c.fingerprint);
    write_snapshot(out, c.sim);

    const RunProgress& r = c.run;
    out.integer("run.iteration", r.iteration);
    out.doubles("run.variables", r.variables);
    std::vector<double> events;
    for (const auto& e : r.events)
        events.insert(events.end(), {e.fired ? 1.0 : 0.0, e.was_true ? 1.0 : 0.0, e.pending});
    out.doubles("run.events", events);
    std::vector<double> motions;
    for (const auto& m : r.motions)
        motions.insert(motions.end(), {static_cast<double>(m.target.kind), static_cast<double>(m.target.index),
                                       m.ramp ? 1.0 : 0.0, m.from, m.to, m.start, m.duration});
    out.doubles("run.motions", motions);
    out.integer("run.limit-exceeded", r.limit_was_exceeded ? 1 : 0);
    out.integers("run.output-rows", r.output_rows);
    for (const auto& o : r.outputs)
        out.text("run.output", o);
    out.integer("end", 0);

    auto partial = file;
    partial += ".partial";
    {
        std::ofstream f(partial, std::ios::binary | std::ios::trunc);
        const std::string bytes = text.str();
        f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        f.close();
        if (!f)
            throw std::runtime_error(partial.string() + ": error: cannot write the checkpoint: " + std::strerror(errno));
    }
    std::error_code ec;
    std::filesystem::rename(partial, file, ec);
    if (ec)
        throw std::runtime_error(file.string() + ": error: cannot write the checkpoint: " + ec.message());
}

namespace {

std::ifstream open_checkpoint(const std::filesystem::path& file)
{
    std::ifstream f(file, std::ios::binary);
    if (!f)
        throw LoadError(file.string(), 0, "", "cannot read the checkpoint: " + std::string(std::strerror(errno)));
    return f;
}

} // namespace

std::filesystem::path checkpoint_script(const std::filesystem::path& file)
{
    std::ifstream f = open_checkpoint(file);
    RecordReader in(f, file.string());
    Checkpoint c;
    header(in, c);
    return c.script;
}

Checkpoint read_checkpoint(const std::filesystem::path& file, const Scenario& s, const Simulation& sim)
{
    std::ifstream f = open_checkpoint(file);
    return read_checkpoint(f, file.string(), s, sim);
}

Checkpoint read_checkpoint(std::istream& text, const std::string& name, const Scenario& s, const Simulation& sim)
{
    RecordReader in(text, name);
    Checkpoint c;
    header(in, c);
    if (c.fingerprint != scenario_fingerprint(s))
        in.fail("fingerprint", "the checkpoint was saved from a different script or aircraft than " + s.file.string() +
                                   " and " + s.vehicle->file.string() + " as they are now; a resumed run would not be "
                                   "the one that was saved");
    c.sim = read_snapshot(in, sim.snapshot());
    if (!(c.sim.start_time == s.start_time))
        in.fail("sim.start-time", "the checkpoint's run starts at another time than the script's");

    RunProgress& r = c.run;
    r.iteration = in.integer("run.iteration");
    if (r.iteration > s.step_count)
        in.fail("run.iteration", "step " + std::to_string(r.iteration) + " is past the run's end (" +
                                     std::to_string(s.step_count) + " steps)");
    r.variables = in.doubles("run.variables", s.variables.size());
    const auto events = in.doubles("run.events", 3 * s.events.size());
    for (std::size_t i = 0; i < s.events.size(); ++i)
        r.events.push_back({events[3 * i] != 0.0, events[3 * i + 1] != 0.0, events[3 * i + 2]});
    const auto motions = in.doubles("run.motions");
    if (motions.size() % motion_fields != 0)
        in.fail("run.motions", "expected " + std::to_string(motion_fields) + " values per motion");
    for (std::size_t i = 0; i < motions.size(); i += motion_fields) {
        const double* m = &motions[i];
        Motion motion;
        const bool signal = m[0] == static_cast<double>(ValueRef::Kind::signal);
        const bool variable = m[0] == static_cast<double>(ValueRef::Kind::variable);
        const double limit = signal ? static_cast<double>(s.vehicle->signals.size()) : static_cast<double>(s.variables.size());
        if (!(signal || variable) || !(m[1] >= 0.0 && m[1] < limit) || m[1] != std::floor(m[1]) ||
            (signal && s.vehicle->signals.info(static_cast<SignalId>(m[1])).access != SignalAccess::input))
            in.fail("run.motions", "motion " + std::to_string(i / motion_fields) + " has no valid target");
        motion.target.kind = signal ? ValueRef::Kind::signal : ValueRef::Kind::variable;
        motion.target.index = static_cast<std::uint32_t>(m[1]);
        motion.ramp = m[2] != 0.0;
        motion.from = m[3];
        motion.to = m[4];
        motion.start = m[5];
        motion.duration = m[6];
        r.motions.push_back(motion);
    }
    r.limit_was_exceeded = in.integer("run.limit-exceeded") != 0;
    r.output_rows = in.integers("run.output-rows", s.outputs.size());
    for (std::size_t i = 0; i < s.outputs.size(); ++i)
        r.outputs.push_back(in.text("run.output"));
    in.integer("end");
    return c;
}

} // namespace kestrel
