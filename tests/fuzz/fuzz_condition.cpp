// libFuzzer target for the condition grammar of script events (engine/script/condition.h): any text
// must parse against the sphere's signals and one script variable, or fail with std::invalid_argument;
// a condition that parses must evaluate. Never a crash, a hang or a sanitizer report: a deeply nested
// condition overflowing the recursive parser's stack is such a crash (tests/fuzz/condition.dict).
#include "model/vehicle.h"
#include "script/condition.h"
#include "script/event_reader.h"

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const std::shared_ptr<const kestrel::Vehicle> vehicle =
        kestrel::load_vehicle(std::filesystem::path(KESTREL_SOURCE_DIR) / "aircraft/nasa/sphere.xml");
    static const std::vector<kestrel::VariableSpec> variables = {{"count", kestrel::Dimension{}, 0.0}};
    static const kestrel::NameResolver resolve = kestrel::make_resolver(*vehicle, variables);
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const kestrel::Condition c = kestrel::Condition::parse(text, resolve);
        (void)c.signals();
        (void)c.evaluate([](const kestrel::ValueRef& r) { return static_cast<double>(r.index) - 2.5; });
    } catch (const std::invalid_argument&) {
    }
    return 0;
}
