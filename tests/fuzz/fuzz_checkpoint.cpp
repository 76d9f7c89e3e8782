// libFuzzer target for checkpoint reading (engine/script/checkpoint.h) against NASA case 1: any bytes
// must read or fail with a LoadError, never crash, hang or trip a sanitizer. With the first byte's
// bit 0 set, the rest follows a valid header (version, script, time, this scenario's fingerprint), so
// that the fingerprint check does not stop every record behind it; clear, the rest is the whole file.
#include "script/checkpoint.h"
#include "script/scenario.h"
#include "xml/error.h"

#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size < 1)
        return 0;
    static const kestrel::Scenario scenario =
        kestrel::load_scenario(std::filesystem::path(KESTREL_SOURCE_DIR) / "scripts/nasa/atmos_01.xml");
    static const kestrel::Simulation sim(scenario.vehicle, scenario.environment, scenario.step);
    static const std::string header = [] {
        const std::string script = scenario.file.string();
        return "kestrel-checkpoint 1 2\nscript " + std::to_string(script.size()) + "\n" + script +
               "\ntime 1 0p+0\nfingerprint 1 " + std::to_string(kestrel::scenario_fingerprint(scenario)) + "\n";
    }();
    std::string text = (data[0] & 1) ? header : std::string();
    text.append(reinterpret_cast<const char*>(data + 1), size - 1);
    std::istringstream in(text);
    try {
        (void)kestrel::read_checkpoint(in, "fuzz.kcp", scenario, sim);
    } catch (const kestrel::LoadError&) {
    }
    return 0;
}
