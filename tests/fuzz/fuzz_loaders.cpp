// libFuzzer target for the aircraft, script and checkpoint loaders: any input must load or fail with a
// LoadError, never crash, hang or trip a sanitizer. The first byte picks the loader (bit 1 set: a
// checkpoint; else bit 0: a script or an aircraft); the rest is the file. A checkpoint's records are
// fuzzed after a valid header for NASA case 1, so that the fingerprint does not stop them all; with
// bit 2 set, each fuzzed line is given its checksum, so that the checks behind it are reached too.
#include "io/crc32.h"
#include "io/record_io.h"
#include "script/checkpoint.h"
#include "script/scenario.h"
#include "model/vehicle.h"
#include "xml/diagnostics.h"
#include "xml/error.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size < 1)
        return 0;
    // Scripts name aircraft relative to themselves: write next to the bundled aircraft folder layout.
    static const std::filesystem::path dir = [] {
        auto d = std::filesystem::temp_directory_path() / ("kestrel-fuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(d / "scripts" / "nasa");
        std::filesystem::create_directories(d / "aircraft");
        std::filesystem::copy(std::filesystem::path(KESTREL_SOURCE_DIR) / "aircraft", d / "aircraft",
                              std::filesystem::copy_options::recursive |
                                  std::filesystem::copy_options::overwrite_existing);
        std::atexit([] {
            std::error_code ec;
            std::filesystem::remove_all(std::filesystem::temp_directory_path() /
                                            ("kestrel-fuzz-" + std::to_string(::getpid())),
                                        ec);
        });
        return d;
    }();
    if (data[0] & 2) {
        static const kestrel::Scenario scenario =
            kestrel::load_scenario(std::filesystem::path(KESTREL_SOURCE_DIR) / "scripts/nasa/atmos_01.xml");
        static const kestrel::Simulation sim(scenario.vehicle, scenario.environment, scenario.step);
        const std::string script = scenario.file.string();
        const auto path = dir / "input.kcp";
        {
            std::ofstream out(path, std::ios::binary | std::ios::trunc);
            kestrel::RecordWriter header(out);
            header.integer("kestrel-checkpoint", 3);
            header.text("script", script);
            const double time = 0.0;
            header.doubles("time", &time, 1);
            header.integer("fingerprint", kestrel::scenario_fingerprint(scenario));
            const std::string_view rest(reinterpret_cast<const char*>(data + 1), size - 1);
            if (!(data[0] & 4)) {
                out << rest;
            } else {
                for (std::size_t at = 0; at < rest.size();) {
                    const auto end = std::min(rest.find('\n', at), rest.size());
                    const auto line = rest.substr(at, end - at);
                    char crc[16];
                    std::snprintf(crc, sizeof crc, " %08x\n", static_cast<unsigned>(kestrel::crc32(line)));
                    out << line << crc;
                    at = end + 1;
                }
            }
        }
        try {
            (void)kestrel::read_checkpoint(path, scenario, sim);
        } catch (const kestrel::LoadError&) {
        }
        return 0;
    }
    const bool script = data[0] & 1;
    const auto path = dir / (script ? "scripts/nasa/input.xml" : "aircraft/input.xml");
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
    }
    bool failed = false;
    try {
        if (script)
            (void)kestrel::load_scenario(path);
        else
            (void)kestrel::load_vehicle(path);
    } catch (const kestrel::LoadError&) {
        failed = true; // expected for bad input
    }
    // The loaders that go on after an error (kestrel validate) throw nothing, and find an error exactly
    // when loading fails.
    static const kestrel::Registry registry = [] {
        kestrel::Registry r;
        kestrel::register_builtin_components(r);
        return r;
    }();
    kestrel::Diagnostics diagnostics;
    if (script)
        (void)kestrel::load_scenario(path, registry, diagnostics);
    else
        (void)kestrel::load_vehicle(path, registry, diagnostics);
    if ((diagnostics.error_count() > 0) != failed)
        std::abort();
    return 0;
}
