// One writer per output folder: a run holds an exclusive lock on FOLDER/.kestrel.lock (flock, released
// by the kernel when the process ends, however it ends) while it writes there, so that two runs into
// one --out fail at once instead of mixing their rows. The lock file stays, empty, so that two folders
// of the same run still compare equal.
#pragma once

#include <filesystem>

namespace kestrel {

class OutputLock {
public:
    // Creates `folder` if needed and locks it; throws std::runtime_error "FOLDER: error: …" when another
    // process holds the lock, or when the folder or its lock file is a symbolic link.
    explicit OutputLock(const std::filesystem::path& folder);
    ~OutputLock();
    OutputLock(const OutputLock&) = delete;
    OutputLock& operator=(const OutputLock&) = delete;

    static constexpr const char* file_name = ".kestrel.lock";

private:
    int fd_ = -1;
};

// Throws std::runtime_error when a folder on the way from `base` to `path` (not `base` itself, the
// user's choice) exists as a symbolic link: an output must not escape its --out folder through one.
void check_no_links_below(const std::filesystem::path& base, const std::filesystem::path& path);

} // namespace kestrel
