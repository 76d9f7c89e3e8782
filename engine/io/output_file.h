// Writing an output so that it is never seen half-written: into PATH.partial, then renamed.
#pragma once

#include <filesystem>
#include <string_view>

namespace kestrel {

// The partial file write_atomic writes first: PATH with ".partial" appended.
std::filesystem::path partial_path(const std::filesystem::path& path);

// Writes `text` to partial_path(path) and renames it to `path`. Throws std::runtime_error
// "PATH: error: cannot write: ..." (the partial file removed) when either step fails.
void write_atomic(const std::filesystem::path& path, std::string_view text);

} // namespace kestrel
