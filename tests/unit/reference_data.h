// Locates the public reference data (../shared/reference or $KESTREL_REFERENCE_DIR) for tests.
// A test whose data is absent prints a KESTREL-SKIP line, which ctest reports as skipped.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

namespace kestrel::test {

inline std::filesystem::path reference_root()
{
    if (const char* env = std::getenv("KESTREL_REFERENCE_DIR"); env && *env)
        return env;
    return KESTREL_DEFAULT_REFERENCE_DIR;
}

// Returns the path of `relative` under the reference root, or nothing after printing the skip line.
inline std::optional<std::filesystem::path> reference_file(const std::string& relative)
{
    const auto path = reference_root() / relative;
    if (std::filesystem::exists(path))
        return path;
    std::cout << "KESTREL-SKIP: reference data " << path.string()
              << " is absent; put the public reference set (NASA TM-2015-218675 check cases, US 1976 table)"
                 " in ../shared/reference or point KESTREL_REFERENCE_DIR at it\n";
    return std::nullopt;
}

inline std::filesystem::path source_dir() { return KESTREL_SOURCE_DIR; }

} // namespace kestrel::test
