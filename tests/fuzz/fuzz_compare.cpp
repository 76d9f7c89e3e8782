// libFuzzer target for kestrel compare (engine/io/compare.h): RUN, REF and tolerance lines, separated
// by NUL bytes, are parsed and compared and the verdict is taken. Every bad input must be a
// std::runtime_error (a located message), never a crash, a hang or a sanitizer report.
#include "io/compare.h"
#include "io/csv_read.h"
#include "io/tolerance.h"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    std::string_view rest(reinterpret_cast<const char*>(data), size);
    std::vector<std::string_view> parts;
    for (std::size_t nul; parts.size() < 2 && (nul = rest.find('\0')) != std::string_view::npos;) {
        parts.push_back(rest.substr(0, nul));
        rest.remove_prefix(nul + 1);
    }
    parts.push_back(rest);
    if (parts.size() < 2)
        return 0;
    try {
        kestrel::CompareOptions options;
        if (parts.size() == 3) {
            std::size_t line_no = 1;
            for (std::string_view tol = parts[2]; !tol.empty(); ++line_no) {
                const std::size_t end = std::min(tol.find('\n'), tol.size());
                if (auto rule = kestrel::parse_tolerance_line(tol.substr(0, end), "tol:" + std::to_string(line_no)))
                    options.rules.push_back(std::move(*rule));
                tol.remove_prefix(std::min(end + 1, tol.size()));
            }
            // The tolerance text's last byte decides --allow-partial, so both verdicts are explored.
            options.allow_partial = !parts[2].empty() && (parts[2].back() & 1);
        }
        const kestrel::CompareReport report =
            kestrel::compare_tables(kestrel::parse_csv(parts[0], "run.csv"), kestrel::parse_csv(parts[1], "ref.csv"), options);
        (void)report.verdict();
    } catch (const std::runtime_error&) {
    }
    return 0;
}
