#include "io/output_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace kestrel {

OutputLock::OutputLock(const std::filesystem::path& folder)
{
    const std::string where = (folder.empty() ? std::filesystem::path(".") : folder).string();
    std::error_code ec;
    std::filesystem::create_directories(folder.empty() ? "." : folder, ec);
    if (ec)
        throw std::runtime_error(where + ": error: cannot create the output folder: " + ec.message());
    const std::filesystem::path lock = (folder.empty() ? std::filesystem::path(".") : folder) / file_name;
    fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd_ < 0)
        throw std::runtime_error(lock.string() + ": error: cannot open the output folder's lock: " +
                                 std::string(errno == ELOOP ? "it is a symbolic link" : std::strerror(errno)));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        const int err = errno;
        ::close(fd_);
        fd_ = -1;
        if (err == EWOULDBLOCK)
            throw std::runtime_error(where + ": error: another kestrel run is writing into this folder; wait for "
                                             "it to end or give another --out");
        throw std::runtime_error(lock.string() + ": error: cannot lock the output folder: " + std::strerror(err));
    }
}

OutputLock::~OutputLock()
{
    if (fd_ >= 0)
        ::close(fd_);
}

void check_no_links_below(const std::filesystem::path& base, const std::filesystem::path& path)
{
    const std::filesystem::path rel = path.lexically_relative(base);
    std::filesystem::path at = base;
    std::error_code ec;
    for (auto it = rel.begin(); it != rel.end(); ++it) {
        at /= *it;
        if (std::filesystem::is_symlink(std::filesystem::symlink_status(at, ec)))
            throw std::runtime_error(at.string() + ": error: is a symbolic link; outputs are not written through "
                                                   "links inside the output folder (remove it or choose another --out)");
    }
}

} // namespace kestrel
