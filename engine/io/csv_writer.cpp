#include "io/csv_writer.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace kestrel {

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
}

void CsvWriter::open_with(const std::filesystem::path& final_path, const std::string& text, std::size_t rows)
{
    create(final_path);
    if (!text.empty() && std::fwrite(text.data(), 1, text.size(), file_) != text.size())
        throw std::runtime_error(partial_.string() + ": error: write failed: " + std::strerror(errno));
    rows_ = rows;
}

std::string CsvWriter::text()
{
    flush();
    if (std::fflush(file_) != 0)
        throw std::runtime_error(partial_.string() + ": error: write failed: " + std::strerror(errno));
    std::FILE* in = std::fopen(partial_.string().c_str(), "rb");
    if (!in)
        throw std::runtime_error(partial_.string() + ": error: cannot read back: " + std::strerror(errno));
    std::string out;
    char chunk[1 << 14];
    for (std::size_t n; (n = std::fread(chunk, 1, sizeof chunk, in)) > 0;)
        out.append(chunk, n);
    std::fclose(in);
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
    // An earlier run's complete file must not survive next to this run's partial one.
    std::filesystem::remove(final_, ec);
    file_ = std::fopen(partial_.string().c_str(), "wb");
    if (!file_)
        throw std::runtime_error(partial_.string() + ": error: cannot write: " + std::strerror(errno));
    buffer_.assign(1 << 16, '\0');
    pos_ = buffer_.data();
    end_ = buffer_.data() + buffer_.size();
    value_limit_ = end_ - max_value_chars;
    rows_ = 0;
    first_in_row_ = true;
}

void CsvWriter::flush()
{
    if (!file_)
        return;
    const auto n = static_cast<std::size_t>(pos_ - buffer_.data());
    if (n && std::fwrite(buffer_.data(), 1, n, file_) != n)
        throw std::runtime_error(partial_.string() + ": error: write failed: " + std::strerror(errno));
    pos_ = buffer_.data();
}

void CsvWriter::close()
{
    if (file_) {
        std::fclose(file_);
        file_ = nullptr;
    }
}

void CsvWriter::commit()
{
    flush();
    if (std::fflush(file_) != 0)
        throw std::runtime_error(partial_.string() + ": error: write failed: " + std::strerror(errno));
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
        // Keep what reached the disk; the caller reports the run's own failure.
    }
    close();
    return partial_;
}

} // namespace kestrel
