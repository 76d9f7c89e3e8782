#include "check/validate.h"

#include "batch/batch_plan.h"
#include "components/registry.h"
#include "model/vehicle.h"
#include "script/scenario.h"
#include "xml/diagnostics.h"

#include <algorithm>
#include <iterator>
#include <set>

namespace kestrel {
namespace {

struct FileKind {
    const char* root;
    void (*load)(const std::filesystem::path&, const Registry&, Diagnostics&);
};

// One line per kind of file: its root element and its loader.
// A batch: its own file first (its first error: a batch is short), then each script it flies with every
// error, listed at the group that names it; then, when all that is clean, the checks kestrel batch makes
// before any flight (a path that names nothing, a value of the wrong dimension, a missing reference).
void validate_batch(const std::filesystem::path& path, const Registry& registry, Diagnostics& diag)
{
    BatchSpec spec;
    try {
        spec = read_batch(path);
    } catch (const LoadError& e) {
        diag.add(e);
        return;
    }
    std::set<std::filesystem::path> seen;
    for (const auto& g : spec.groups) {
        if (!seen.insert(g.script).second)
            continue;
        Diagnostics nested;
        load_scenario(g.script, registry, nested);
        diag.merge(nested, g.origin_line);
    }
    if (diag.error_count() > 0) {
        diag.skip();
        return;
    }
    try {
        VehicleCache vehicles(registry, false);
        check_batch(spec, registry, vehicles, {});
    } catch (const LoadError& e) {
        diag.add(e);
    }
}

const FileKind file_kinds[] = {
    {"aircraft", [](const std::filesystem::path& p, const Registry& r, Diagnostics& d) { load_vehicle(p, r, d); }},
    {"script", [](const std::filesystem::path& p, const Registry& r, Diagnostics& d) { load_scenario(p, r, d); }},
    {"batch", validate_batch},
};

} // namespace

std::string known_file_kinds()
{
    std::string out;
    const std::size_t n = std::size(file_kinds);
    for (std::size_t i = 0; i < n; ++i)
        out += (i == 0 ? "<" : i + 1 == n ? " or <" : ", <") + std::string(file_kinds[i].root) + ">";
    return out;
}

Validation validate_file(const std::filesystem::path& path, const Registry& registry)
{
    Diagnostics diag;
    try {
        // Read once here for the errors of the file itself and its root; the loader reads it again.
        XmlDocument doc(path);
        const std::string root = doc.root_name();
        if (root.empty())
            throw LoadError(doc.file(), 1, "", "no root element; expected " + known_file_kinds());
        const auto* kind = std::find_if(std::begin(file_kinds), std::end(file_kinds),
                                        [&](const FileKind& k) { return root == k.root; });
        if (kind == std::end(file_kinds))
            doc.root(root.c_str()).fail("root element must be " + known_file_kinds());
        kind->load(path, registry, diag);
    } catch (const LoadError& e) {
        diag.add(e);
    }
    return {diag.in_file_order(), diag.skipped()};
}

} // namespace kestrel
