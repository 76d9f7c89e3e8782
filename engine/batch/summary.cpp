#include "batch/summary.h"

#include "io/number_format.h"
#include "io/output_file.h"

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace kestrel {
namespace {

// RFC 4180: a field with a comma, a quote or a line break is quoted, its quotes doubled.
std::string field(const std::string& text)
{
    if (text.find_first_of(",\"\r\n") == std::string::npos)
        return text;
    std::string out = "\"";
    for (char c : text)
        out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

std::uint64_t fnv1a(std::uint64_t h, const std::string& bytes)
{
    for (unsigned char c : bytes) {
        h ^= c;
        h *= 0x100000001b3ull;
    }
    return h;
}

std::string file_bytes(const std::filesystem::path& p)
{
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string read_required(const std::filesystem::path& p)
{
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec))
        throw std::runtime_error(p.string() + ": error: no such file (is this a shard folder of kestrel batch --shard?)");
    return file_bytes(p);
}

ShardRecord read_shard_record(const std::filesystem::path& folder)
{
    const std::filesystem::path p = folder / "shard.txt";
    std::istringstream in(read_required(p));
    ShardRecord r;
    std::string line, key;
    int n = 0;
    while (std::getline(in, line)) {
        ++n;
        std::istringstream l(line);
        l >> key;
        bool ok = true;
        if (n == 1)
            ok = line == "kestrel batch shard";
        else if (key == "fingerprint")
            ok = static_cast<bool>(l >> r.fingerprint);
        else if (key == "flights")
            ok = static_cast<bool>(l >> r.flights);
        else if (key == "shard") {
            std::string of;
            ok = static_cast<bool>(l >> r.k >> of >> r.n) && of == "of" && r.k >= 1 && r.k <= r.n;
        } else if (key == "complete") {
            std::string v;
            ok = static_cast<bool>(l >> v) && (v == "yes" || v == "no");
            r.complete = v == "yes";
        } else
            ok = false;
        if (!ok)
            throw std::runtime_error(p.string() + ":" + std::to_string(n) + ": error: damaged shard record: '" + line + "'");
    }
    if (r.fingerprint.empty() || n != 5)
        throw std::runtime_error(p.string() + ": error: damaged shard record: it needs 5 lines, has " + std::to_string(n));
    return r;
}

} // namespace

std::string summary_header(const BatchSpec& spec)
{
    std::string h = "index,script";
    for (const auto& c : spec.parameter_columns())
        h += "," + c;
    h += ",status,steps,time [s]";
    for (const auto& v : spec.values)
        h += "," + v.header;
    return h + ",compare,detail\n";
}

std::string summary_rows(const BatchSpec& spec, const BatchResult& result)
{
    std::string rows;
    for (std::size_t i = 0; i < result.flights.size(); ++i) {
        const FlightOutcome& o = result.flights[i];
        if (!o.finished)
            continue;
        const PlannedFlight plan = plan_flight(spec, result.first + i);
        std::string row = std::to_string(plan.index) + "," + field(plan.group->script_text);
        for (const auto& p : plan.parameters)
            row += "," + p;
        row += std::string(",") + status_name(o.status) + "," + std::to_string(o.steps) + "," +
               (o.status == FlightStatus::load_error ? "" : format_double(o.time));
        for (std::size_t v = 0; v < spec.values.size(); ++v)
            row += "," + (v < o.values.size() ? format_double(o.values[v]) : std::string());
        rows += row + "," + o.compare + "," + field(o.detail) + "\n";
    }
    return rows;
}

std::string fingerprint_batch(const BatchSpec& spec)
{
    std::uint64_t h = 0xcbf29ce484222325ull;
    if (!spec.file.empty())
        h = fnv1a(h, file_bytes(spec.file));
    for (const auto& g : spec.groups)
        h = fnv1a(fnv1a(h, g.script_text), file_bytes(g.script));
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

void write_shard_record(const std::filesystem::path& folder, const ShardRecord& r)
{
    write_atomic(folder / "shard.txt", "kestrel batch shard\nfingerprint " + r.fingerprint + "\nflights " +
                                              std::to_string(r.flights) + "\nshard " + std::to_string(r.k) + " of " +
                                              std::to_string(r.n) + "\ncomplete " + (r.complete ? "yes" : "no") + "\n");
}

std::string merge_shards(const std::vector<std::filesystem::path>& folders)
{
    if (folders.empty())
        throw std::runtime_error("batch merge: no shard folders given");
    std::map<std::uint64_t, std::pair<std::filesystem::path, std::string>> by_k;
    ShardRecord first;
    std::string header;
    for (const auto& folder : folders) {
        const ShardRecord r = read_shard_record(folder);
        const std::string where = folder.string() + ": error: ";
        if (by_k.empty())
            first = r;
        else if (r.fingerprint != first.fingerprint || r.flights != first.flights)
            throw std::runtime_error(where + "shard of another batch (or of the batch as it was before an edit) than " +
                                     folders.front().string());
        else if (r.n != first.n)
            throw std::runtime_error(where + "shard " + std::to_string(r.k) + " of " + std::to_string(r.n) +
                                     ", but " + folders.front().string() + " is one of " + std::to_string(first.n));
        if (by_k.count(r.k))
            throw std::runtime_error(where + "shard " + std::to_string(r.k) + " is also " + by_k[r.k].first.string());
        if (!r.complete)
            throw std::runtime_error(where + "shard " + std::to_string(r.k) + " of " + std::to_string(r.n) +
                                     " did not finish (interrupted); run it again with --shard " + std::to_string(r.k) +
                                     "/" + std::to_string(r.n));
        const std::string text = read_required(folder / "summary.csv");
        const auto eol = text.find('\n');
        const std::string h = text.substr(0, eol == std::string::npos ? text.size() : eol + 1);
        if (header.empty())
            header = h;
        else if (h != header)
            throw std::runtime_error(where + "summary.csv has another header than " + folders.front().string());
        const Shard s{r.k, r.n};
        std::uint64_t expect = s.first(r.flights);
        std::istringstream rows(text.substr(h.size()));
        std::string row;
        while (std::getline(rows, row)) {
            if (row.rfind(std::to_string(expect) + ",", 0) != 0)
                throw std::runtime_error(where + "summary.csv: row " + std::to_string(expect - s.first(r.flights) + 2) +
                                         " is not flight " + std::to_string(expect));
            ++expect;
        }
        if (expect != s.end(r.flights))
            throw std::runtime_error(where + "summary.csv holds " + std::to_string(expect - s.first(r.flights)) +
                                     " flights of the shard's " + std::to_string(s.end(r.flights) - s.first(r.flights)));
        by_k[r.k] = {folder, text.substr(h.size())};
    }
    std::string missing;
    for (std::uint64_t k = 1; k <= first.n; ++k)
        if (!by_k.count(k))
            missing += (missing.empty() ? "" : ", ") + std::to_string(k);
    if (!missing.empty())
        throw std::runtime_error("batch merge: error: shards " + missing + " of " + std::to_string(first.n) +
                                 " are missing; run each with --shard K/" + std::to_string(first.n));
    std::string out = header;
    for (const auto& [k, entry] : by_k)
        out += entry.second;
    return out;
}

} // namespace kestrel
