#include "batch/batch_plan.h"

#include "io/number_format.h"
#include "xml/error.h"

#include <algorithm>

namespace kestrel {
namespace {

std::string replace_all(std::string text, const std::string& what, const std::string& with)
{
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + with.size()))
        text.replace(at, what.size(), with);
    return text;
}

// The sizes of the groups' index ranges, to find the group of a batch index.
const BatchGroup& group_of(const BatchSpec& spec, std::uint64_t index, std::uint64_t& local)
{
    local = index;
    for (const auto& g : spec.groups) {
        if (local < g.count())
            return g;
        local -= g.count();
    }
    throw std::out_of_range("flight index " + std::to_string(index) + " is past the batch's " +
                            std::to_string(spec.count()) + " flights");
}

} // namespace

PlannedFlight plan_flight(const BatchSpec& spec, std::uint64_t index)
{
    PlannedFlight f;
    f.index = index;
    std::uint64_t local = 0;
    const BatchGroup& g = group_of(spec, index, local);
    f.group = &g;
    const auto columns = spec.parameter_columns();
    f.parameters.assign(columns.size(), "");
    std::vector<std::string> values(g.parameters.size());
    if (g.kind == BatchGroup::Kind::sweep) {
        std::uint64_t rest = local;
        for (std::size_t p = g.parameters.size(); p-- > 0;) {
            const auto n = g.parameters[p].values.size();
            values[p] = g.parameters[p].values[rest % n];
            rest /= n;
        }
    } else if (g.kind == BatchGroup::Kind::dispersion) {
        for (std::size_t p = 0; p < g.parameters.size(); ++p) {
            Random rng(g.seed, local, p);
            values[p] = format_double(draw(*g.parameters[p].distribution, rng));
        }
    }
    for (std::size_t p = 0; p < g.parameters.size(); ++p) {
        const BatchParameter& param = g.parameters[p];
        XmlEdit e = param.edit;
        e.value = values[p];
        (param.aircraft ? f.aircraft_edits : f.script_edits).push_back(std::move(e));
        const std::string column = param.name + (param.unit.empty() ? "" : " [" + param.unit + "]");
        f.parameters[std::find(columns.begin(), columns.end(), column) - columns.begin()] = values[p];
    }
    const std::string pattern = !g.reference.empty() ? g.reference : spec.compare ? spec.compare->reference : "";
    if (!pattern.empty()) {
        const std::string named = replace_all(replace_all(pattern, "{index}", std::to_string(index)), "{script}",
                                              g.script.stem().string());
        f.reference = (spec.file.parent_path() / named).string();
    }
    return f;
}

std::uint64_t Shard::first(std::uint64_t count) const
{
    // No overflow: a batch has at most 10^7 flights and N is at most 10^5.
    return (k - 1) * count / n;
}

std::uint64_t Shard::end(std::uint64_t count) const
{
    return k * count / n;
}

std::shared_ptr<const Vehicle> VehicleCache::get(const std::filesystem::path& aircraft, const std::vector<XmlEdit>& edits)
{
    const std::string key = aircraft.string() + '\x1d' + edits_key(edits);
    // One lock over the load too: two flights of one vehicle must not load it twice, and loads are
    // short beside flights.
    std::lock_guard lock(mutex_);
    if (keep_) {
        if (auto it = kept_.find(key); it != kept_.end())
            return it->second;
    } else if (auto it = shared_.find(key); it != shared_.end()) {
        if (auto v = it->second.lock())
            return v;
    }
    auto vehicle = load_vehicle(aircraft, registry_, edits);
    ++loads_;
    if (keep_)
        kept_[key] = vehicle;
    else {
        std::erase_if(shared_, [](const auto& kv) { return kv.second.expired(); });
        shared_[key] = vehicle;
    }
    return vehicle;
}

std::size_t VehicleCache::loads() const
{
    std::lock_guard lock(mutex_);
    return loads_;
}

bool keep_vehicles(const BatchSpec& spec)
{
    // A sweep's distinct vehicles are the grid of its aircraft parameters; a dispersion draws a new one
    // per flight. Keep them when they are few.
    std::uint64_t distinct = 0;
    for (const auto& g : spec.groups) {
        std::uint64_t n = 1;
        for (const auto& p : g.parameters)
            if (p.aircraft)
                n = g.kind == BatchGroup::Kind::dispersion ? g.count() : n * p.values.size();
        distinct += n;
    }
    return distinct <= 4096;
}

Scenario load_flight(const PlannedFlight& flight, const Registry& registry, VehicleCache& vehicles)
{
    ScenarioEdits edits;
    edits.script = flight.script_edits;
    edits.aircraft = flight.aircraft_edits;
    edits.vehicle = [&](const std::filesystem::path& aircraft) { return vehicles.get(aircraft, flight.aircraft_edits); };
    return load_scenario(flight.group->script, registry, edits);
}

std::vector<SignalId> summary_signals(const BatchSpec& spec, const Vehicle& vehicle)
{
    std::vector<SignalId> ids;
    for (const auto& v : spec.values) {
        const auto id = vehicle.signals.find(v.signal);
        if (!id)
            throw LoadError(v.origin_file, v.origin_line, v.origin_element,
                            "the aircraft " + vehicle.file.string() + " has no signal '" + v.signal +
                                "' (kestrel signals lists them)");
        const Dimension& d = vehicle.signals.info(*id).dim;
        if (!v.unit.empty() && !(v.to.dim == d))
            throw LoadError(v.origin_file, v.origin_line, v.origin_element,
                            "unit '" + v.unit + "' measures " + describe(v.to.dim) + ", not " + describe(d) + " (the dimension of " +
                                v.signal + ")");
        ids.push_back(*id);
    }
    return ids;
}

void check_batch(const BatchSpec& spec, const Registry& registry, VehicleCache& vehicles, const Shard& shard)
{
    const std::uint64_t count = spec.count();
    std::uint64_t first = 0;
    for (const auto& g : spec.groups) {
        const PlannedFlight f = plan_flight(spec, first);
        Scenario s;
        try {
            s = load_flight(f, registry, vehicles);
        } catch (const LoadError& e) {
            // An edit's path error is the batch file's own, already located there.
            if (!spec.file.empty() && e.file() == spec.file.string())
                throw;
            // A script that does not load is that flight's failure; a sweep or a dispersion whose first
            // flight does not load is the batch's (a value of the wrong dimension, say).
            if (g.kind == BatchGroup::Kind::flight) {
                first += g.count();
                continue;
            }
            std::string given;
            for (const auto* edits : {&f.script_edits, &f.aircraft_edits})
                for (const auto& e : *edits)
                    given += (given.empty() ? " (" : ", ") + e.path + " = " + e.value + (e.unit.empty() ? "" : " " + e.unit);
            given += ")";
            throw LoadError(g.origin_file, g.origin_line, g.kind == BatchGroup::Kind::sweep ? "<sweep>" : "<dispersion>",
                            "flight " + std::to_string(first) + given + " does not load: " + e.what());
        }
        summary_signals(spec, *s.vehicle);
        if (spec.compare) {
            const bool has = std::any_of(s.outputs.begin(), s.outputs.end(),
                                         [&](const OutputSpec& o) { return o.file == spec.compare->output; });
            if (!has) {
                std::string known;
                for (const auto& o : s.outputs)
                    known += (known.empty() ? "" : ", ") + o.file;
                throw LoadError(spec.compare->origin_file, spec.compare->origin_line, "<compare>",
                                "the script " + g.script_text + " writes no output '" + spec.compare->output +
                                    "'; it writes " + (known.empty() ? "none" : known));
            }
        }
        first += g.count();
    }
    for (std::uint64_t i = shard.first(count); i < shard.end(count) && spec.compare; ++i) {
        const PlannedFlight f = plan_flight(spec, i);
        std::error_code ec;
        if (!f.reference.empty() && !std::filesystem::is_regular_file(f.reference, ec))
            throw LoadError(spec.compare->origin_file, spec.compare->origin_line, "<compare>",
                            "flight " + std::to_string(i) + "'s reference '" + f.reference + "' does not exist");
    }
}

} // namespace kestrel
