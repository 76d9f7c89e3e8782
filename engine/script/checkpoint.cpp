#include "script/checkpoint.h"

#include "io/csv_writer.h"
#include "io/record_io.h"
#include "script/checkpoint_checks.h"
#include "xml/error.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace kestrel {
namespace {

// 3: a CRC-32 ending every record, an absolute script path; 2: sim.held.
constexpr std::uint64_t format_version = 3;
const char* const other_version = "a checkpoint is read by a Kestrel of its own format: fly the run again with --save-at";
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

RecordReader& header(RecordReader& in, Checkpoint& c, CheckpointLines& lines)
{
    in.version("kestrel-checkpoint", format_version, other_version);
    c.script = in.text("script");
    lines.script = in.line();
    if (!c.script.is_absolute())
        in.fail_at(lines.script, "script", "the script's path '" + c.script.string().substr(0, 200) + "' is not absolute");
    c.time = in.doubles("time", 1)[0];
    lines.time = in.line();
    c.fingerprint = in.integer("fingerprint");
    return in;
}

bool flag(RecordReader& in, const std::string& name, int& line)
{
    const auto v = in.integer(name);
    line = in.line();
    if (v > 1)
        in.fail(name, "expected 0 or 1, found " + std::to_string(v));
    return v == 1;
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
    out.text("script", std::filesystem::absolute(c.script).lexically_normal().string());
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
    CheckpointLines lines;
    header(in, c, lines);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(c.script, ec))
        in.fail_at(lines.script, "script", "the script it was saved from, " + c.script.string() +
                                               ", is not there (moved?); give it: kestrel run SCRIPT --resume FILE");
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
    CheckpointLines lines;
    header(in, c, lines);
    if (c.fingerprint != scenario_fingerprint(s))
        in.fail("fingerprint", "the checkpoint was saved from a different script or aircraft than " + s.file.string() +
                                   " and " + s.vehicle->file.string() + " as they are now; a resumed run would not be "
                                   "the one that was saved");
    c.sim = read_snapshot(in, sim.snapshot());

    RunProgress& r = c.run;
    r.iteration = in.integer("run.iteration");
    lines.iteration = in.line();
    r.variables = in.doubles("run.variables", s.variables.size());
    lines.events_read = in.doubles("run.events", 3 * s.events.size());
    lines.events = in.line();
    const auto& events = lines.events_read;
    for (std::size_t i = 0; i < s.events.size(); ++i)
        r.events.push_back({events[3 * i] != 0.0, events[3 * i + 1] != 0.0, events[3 * i + 2]});
    lines.motions_read = in.doubles("run.motions");
    lines.motions = in.line();
    const auto& motions = lines.motions_read;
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
            in.fail("run.motions", "motion " + std::to_string(i / motion_fields + 1) + " has no valid target");
        motion.target.kind = signal ? ValueRef::Kind::signal : ValueRef::Kind::variable;
        motion.target.index = static_cast<std::uint32_t>(m[1]);
        motion.ramp = m[2] != 0.0;
        motion.from = m[3];
        motion.to = m[4];
        motion.start = m[5];
        motion.duration = m[6];
        r.motions.push_back(motion);
    }
    r.limit_was_exceeded = flag(in, "run.limit-exceeded", lines.limit);
    r.output_rows = in.integers("run.output-rows", s.outputs.size());
    lines.output_rows = in.line();
    for (std::size_t i = 0; i < s.outputs.size(); ++i) {
        r.outputs.push_back(in.text("run.output"));
        lines.outputs.push_back(in.line());
    }
    in.integer("end");
    in.finish("end");
    cross_check(in, lines, c, s);
    return c;
}

namespace {

// The same file, or the same place for one that does not exist yet.
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b)
{
    std::error_code ea, eb;
    if (std::filesystem::exists(a, ea) && std::filesystem::exists(b, eb))
        return std::filesystem::equivalent(a, b, ea);
    const auto canonical = [](const std::filesystem::path& p) {
        std::error_code ec;
        auto c = std::filesystem::weakly_canonical(std::filesystem::absolute(p, ec), ec);
        return ec ? std::filesystem::absolute(p).lexically_normal() : c;
    };
    return canonical(a) == canonical(b);
}

} // namespace

std::string checkpoint_overwrites(const std::filesystem::path& file, const Scenario& s,
                                  const std::filesystem::path& out_dir)
{
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec))
        return "a folder";
    std::vector<std::pair<std::filesystem::path, std::string>> taken = {{s.file, "the script"},
                                                                        {s.vehicle->file, "the aircraft"}};
    for (const auto& o : s.outputs) {
        taken.push_back({out_dir / o.file, "the output"});
        taken.push_back({CsvWriter::partial_path(out_dir / o.file), "the partial output"});
    }
    auto partial = file;
    partial += ".partial"; // written first, then renamed
    for (const auto& [path, what] : taken)
        if (same_file(file, path) || same_file(partial, path))
            return what + " " + path.string();
    return {};
}

} // namespace kestrel
