#include "io/csv_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace kestrel {

namespace {

// Writes all of [data, data + n) at the end of `fd`; false with errno on a short or failed write.
bool write_all(int fd, const char* data, std::size_t n, std::uint64_t& written)
{
    while (n > 0) {
        const ssize_t k = ::write(fd, data, n);
        if (k < 0 && errno == EINTR)
            continue;
        if (k <= 0) {
            if (k == 0)
                errno = ENOSPC;
            return false;
        }
        data += k;
        n -= static_cast<std::size_t>(k);
        written += static_cast<std::uint64_t>(k);
    }
    return true;
}

} // namespace

CsvWriter::~CsvWriter() { close(); }

std::filesystem::path CsvWriter::partial_path(const std::filesystem::path& final_path)
{
    auto p = final_path;
    p.replace_extension(".partial.csv");
    return p;
}

void CsvWriter::open(const std::filesystem::path& final_path, const std::vector<std::string>& header)
{
    create(final_path);
    for (std::size_t i = 0; i < header.size(); ++i) {
        if (end_ - pos_ < static_cast<std::ptrdiff_t>(header[i].size() + 2))
            flush();
        if (i)
            *pos_++ = ',';
        std::memcpy(pos_, header[i].data(), header[i].size());
        pos_ += header[i].size();
    }
    *pos_++ = '\n';
    row_end_ = pos_;
}

void CsvWriter::open_with(const std::filesystem::path& final_path, const std::string& text, std::size_t rows)
{
    create(final_path);
    if (!write_all(fd_, text.data(), text.size(), written_))
        throw std::runtime_error(partial_.string() + ": error: write failed: " + std::strerror(errno));
    whole_ = written_;
    rows_ = rows;
}

std::string CsvWriter::text()
{
    flush();
    std::string out(static_cast<std::size_t>(written_), '\0');
    std::size_t got = 0;
    while (got < out.size()) {
        const ssize_t k = ::pread(fd_, out.data() + got, out.size() - got, static_cast<off_t>(got));
        if (k < 0 && errno == EINTR)
            continue;
        if (k <= 0)
            throw std::runtime_error(partial_.string() + ": error: cannot read back: " +
                                     (k == 0 ? std::string("the file is shorter than written") : std::strerror(errno)));
        got += static_cast<std::size_t>(k);
    }
    return out;
}

void CsvWriter::create(const std::filesystem::path& final_path)
{
    final_ = final_path;
    partial_ = partial_path(final_path);
    std::error_code ec;
    if (!final_.parent_path().empty())
        std::filesystem::create_directories(final_.parent_path(), ec);
    if (ec)
        throw std::runtime_error(final_.parent_path().string() + ": error: cannot create folder: " + ec.message());
    // An earlier run's files must not survive next to this run's: removing a name removes a symbolic
    // link itself, never what it points at.
    std::filesystem::remove(final_, ec);
    std::filesystem::remove(partial_, ec);
    // Created here, now: O_EXCL refuses a file (or a link) that appeared since.
    fd_ = ::open(partial_.c_str(), O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd_ < 0)
        throw std::runtime_error(partial_.string() + ": error: cannot create: " + std::strerror(errno));
    buffer_.assign(1 << 16, '\0');
    pos_ = buffer_.data();
    end_ = buffer_.data() + buffer_.size();
    value_limit_ = end_ - max_value_chars;
    row_end_ = nullptr;
    written_ = whole_ = 0;
    rows_ = 0;
    first_in_row_ = true;
}

void CsvWriter::flush()
{
    if (fd_ < 0)
        return;
    const auto n = static_cast<std::size_t>(pos_ - buffer_.data());
    const std::uint64_t before = written_;
    if (!write_all(fd_, buffer_.data(), n, written_)) {
        const int err = errno;
        // Back to the last whole row, so that the file never ends in half a number.
        if (::ftruncate(fd_, static_cast<off_t>(whole_)) == 0)
            written_ = whole_;
        pos_ = buffer_.data();
        row_end_ = nullptr;
        throw std::runtime_error(partial_.string() + ": error: write failed: " + std::strerror(err) +
                                 "; the file is kept up to its last whole row");
    }
    if (row_end_)
        whole_ = before + static_cast<std::uint64_t>(row_end_ - buffer_.data());
    row_end_ = nullptr;
    pos_ = buffer_.data();
}

void CsvWriter::close()
{
    if (fd_ >= 0) {
        ::close(fd_);
        fd_ = -1;
    }
}

void CsvWriter::commit()
{
    flush();
    close();
    std::error_code ec;
    std::filesystem::rename(partial_, final_, ec);
    if (ec)
        throw std::runtime_error(final_.string() + ": error: cannot rename the finished output: " + ec.message());
}

std::filesystem::path CsvWriter::abandon()
{
    try {
        flush();
    } catch (const std::runtime_error&) {
        // flush() has cut the file back to its last whole row; the caller reports the run's own failure.
    }
    close();
    return partial_;
}

} // namespace kestrel
