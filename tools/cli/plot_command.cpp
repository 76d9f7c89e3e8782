// kestrel plot FILE.csv [REF.csv ...] --y COL[,COL...] [--x COL] -o OUT.svg|OUT.png: one plot as a
// standalone SVG, or as PNG through rsvg-convert (Debian package librsvg2-bin), e.g. for README images.
#include "commands.h"

#include "cli_args.h"

#include "io/csv_read.h"
#include "report/column_label.h"
#include "report/html_report.h"
#include "io/output_file.h"
#include "report/rfc4180.h"
#include "report/summary_csv.h"
#include "report/summary_report.h"
#include "report/svg_plot.h"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

extern char** environ;

namespace {

using kestrel::UsageError;

constexpr const char* usage_text =
    "usage: kestrel plot FILE.csv [REF.csv ...] --y COL[,COL...] [--x COL] -o OUT.svg|OUT.png [--title TEXT]\n"
    "\n"
    "Draws the columns --y of FILE and of each REF that has them against --x (default: time), in one\n"
    "plot with a legend naming each file. For a batch summary (kestrel batch), --y is one value column\n"
    "and --x a swept parameter (default: the first). OUT.svg is a standalone SVG; OUT.png is made from\n"
    "it by rsvg-convert (Debian package librsvg2-bin). The output is written as OUT.partial, then renamed.\n"
    "\n"
    "Exit status: 0 written, 1 a file that cannot be read or written (or no rsvg-convert), 2 a usage\n"
    "error (an unknown option, a column a file does not have).\n";

// Runs rsvg-convert on `svg`, writing `png`; throws with the package to install when it is missing.
void svg_to_png(const std::filesystem::path& svg, const std::filesystem::path& png, const std::string& out)
{
    const std::string svg_text = svg.string(), png_text = png.string();
    std::string a0 = "rsvg-convert", a1 = "--format=png", a2 = "--output=" + png_text;
    std::string a3 = svg_text;
    char* argv[] = {a0.data(), a1.data(), a2.data(), a3.data(), nullptr};
    pid_t pid = 0;
    const int rc = posix_spawnp(&pid, "rsvg-convert", nullptr, nullptr, argv, environ);
    if (rc != 0)
        throw std::runtime_error(out + ": error: cannot make a PNG: rsvg-convert " +
                                 (rc == ENOENT ? std::string("is not installed (Debian package librsvg2-bin: "
                                                             "apt-get install librsvg2-bin)")
                                               : std::string("could not start: ") + std::strerror(rc)));
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR)
            throw std::runtime_error(out + ": error: cannot make a PNG: waiting for rsvg-convert failed");
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw std::runtime_error(out + ": error: cannot make a PNG: rsvg-convert failed");
}

bool summary_file(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw std::runtime_error(path + ": error: cannot open file");
    std::string line;
    std::getline(in, line);
    const kestrel::TextCsv head = kestrel::parse_text_csv(line, path);
    return !head.records.empty() && kestrel::is_batch_summary_header(head.records[0]);
}

} // namespace

int command_plot(const std::vector<std::string>& args)
{
    std::vector<std::string> files, ys;
    std::string x, out, title;
    try {
        kestrel::ArgReader r(args);
        while (r.next()) {
            const std::string& arg = r.arg();
            if (arg == "--help" || arg == "-h") {
                std::cout << usage_text;
                return 0;
            } else if (arg == "--y") {
                ys = kestrel::split_list(r.value());
            } else if (arg == "--x") {
                x = r.value();
            } else if (arg == "-o" || arg == "--out") {
                out = r.value();
            } else if (arg == "--title") {
                title = r.value();
            } else if (r.is_option()) {
                throw UsageError("unknown option '" + r.given() + "'");
            } else {
                files.push_back(arg);
            }
        }
        if (files.empty())
            throw UsageError("expected FILE.csv, got no file");
        if (ys.empty())
            throw UsageError("--y COL[,COL...] is required");
        if (out.empty())
            throw UsageError("-o OUT.svg or -o OUT.png is required");
        const std::string ext = std::filesystem::path(out).extension().string();
        if (ext != ".svg" && ext != ".png")
            throw UsageError("-o " + out + ": the output must end in .svg or .png");

        kestrel::PlotSpec spec;
        if (summary_file(files[0])) {
            if (files.size() > 1 || ys.size() > 1)
                throw UsageError("a batch summary (" + files[0] + ") is plotted alone, with one --y value column");
            spec = kestrel::summary_plot(kestrel::parse_batch_summary(kestrel::read_text_csv(files[0])), x, ys[0]);
        } else {
            std::vector<kestrel::CsvTable> tables;
            for (const auto& f : files)
                tables.push_back(kestrel::read_csv(f));
            std::vector<const kestrel::CsvTable*> pointers;
            for (const auto& t : tables)
                pointers.push_back(&t);
            const std::string xh = x.empty() ? "time" : x;
            std::vector<std::string> yh;
            for (const auto& y : ys)
                yh.push_back(tables[0].header[kestrel::require_column(tables[0].header, y, "--y", files[0])]);
            std::string joined;
            for (const auto& h : yh)
                joined += (joined.empty() ? "" : ", ") + h;
            spec = kestrel::table_plot(pointers, xh, yh, joined);
        }
        if (!title.empty())
            spec.title = title;
        spec.standalone = true;
        const std::string svg = kestrel::render_svg(spec);
        if (ext == ".svg") {
            kestrel::write_atomic(out, svg);
        } else {
            const std::filesystem::path partial = kestrel::partial_path(out);
            std::filesystem::path svg_file = partial;
            svg_file += ".svg";
            kestrel::write_atomic(svg_file, svg);
            try {
                svg_to_png(svg_file, partial, out);
            } catch (...) {
                std::filesystem::remove(svg_file);
                std::filesystem::remove(partial);
                throw;
            }
            std::filesystem::remove(svg_file);
            std::error_code ec;
            std::filesystem::rename(partial, out, ec);
            if (ec)
                throw std::runtime_error(out + ": error: cannot write: " + ec.message());
        }
        std::cout << "plot: wrote " << out << "\n";
        return 0;
    } catch (const UsageError& e) {
        std::cerr << "kestrel plot: error: " << e.what() << "\n(kestrel plot --help describes the options)\n";
        return 2;
    } catch (const kestrel::ColumnError& e) {
        std::cerr << "kestrel plot: error: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << e.what() << "\n";
        return 1;
    }
}
