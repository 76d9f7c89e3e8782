#include "io/output_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace kestrel {

std::filesystem::path partial_path(const std::filesystem::path& path)
{
    std::filesystem::path p = path;
    p += ".partial";
    return p;
}

void write_atomic(const std::filesystem::path& path, std::string_view text)
{
    const std::filesystem::path partial = partial_path(path);
    const auto fail = [&](const std::string& why) {
        std::error_code ignored;
        std::filesystem::remove(partial, ignored);
        throw std::runtime_error(path.string() + ": error: cannot write: " + why);
    };
    {
        std::ofstream out(partial, std::ios::binary | std::ios::trunc);
        if (!out)
            fail(std::strerror(errno));
        out.write(text.data(), static_cast<std::streamsize>(text.size()));
        out.close();
        if (!out)
            fail("write failed");
    }
    std::error_code ec;
    std::filesystem::rename(partial, path, ec);
    if (ec)
        fail(ec.message());
}

} // namespace kestrel
