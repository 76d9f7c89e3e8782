// kestrel batch: fly a batch file (a list of flights, a sweep, a dispersion) or several scripts on all
// cores, one folder per flight and a summary CSV; kestrel batch merge joins the summaries of shards.
#include "commands.h"

#include "interrupt.h"

#include "batch/summary.h"
#include "components/registry.h"
#include "io/output_file.h"
#include "io/output_lock.h"
#include "xml/error.h"

#include <charconv>
#include <cstdio>
#include <iostream>
#include <map>
#include <unistd.h>

namespace {

const char* usage_text =
    "usage: kestrel batch BATCH.xml [-j N] [--out DIR] [--shard K/N] [--quiet]\n"
    "       kestrel batch SCRIPT.xml SCRIPT.xml ... [-j N] [--out DIR] [--shard K/N] [--quiet]\n"
    "       kestrel batch merge SHARD_DIR ... -o SUMMARY.csv\n"
    "  -j N          threads (default: every core)\n"
    "  --out DIR     outputs (default out/batch): DIR/summary.csv and DIR/flights/NNNN/ per flight;\n"
    "                with --shard, DIR/shard-K-of-N/ holds them\n"
    "  --shard K/N   fly only the K-th of N slices of the flights (a cluster job array)\n"
    "  --quiet       no progress\n"
    "exit status: 0 every flight ok, 1 bad input, 2 bad usage, 3 a flight failed (see its row in the\n"
    "summary), 128 + the signal for SIGINT (130), SIGTERM (143) or SIGHUP (129): the summary holds the\n"
    "flights that finished\n";

std::optional<std::uint64_t> whole(const std::string& text)
{
    std::uint64_t v = 0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size())
        return std::nullopt;
    return v;
}

// The progress of a batch: a bar redrawn in place on a terminal, a plain line every tenth otherwise.
class ProgressLine {
public:
    explicit ProgressLine(bool quiet) : quiet_(quiet), tty_(isatty(STDERR_FILENO) == 1) {}

    void operator()(const kestrel::BatchProgress& p)
    {
        if (quiet_ || p.total == 0)
            return;
        const double rate = p.elapsed > 0.0 ? static_cast<double>(p.done) / p.elapsed : 0.0;
        const double left = rate > 0.0 ? static_cast<double>(p.total - p.done) / rate : 0.0;
        char line[160];
        std::snprintf(line, sizeof line, "%llu/%llu flights, %llu failed, %.1f flights/s, %.0f s left",
                      static_cast<unsigned long long>(p.done), static_cast<unsigned long long>(p.total),
                      static_cast<unsigned long long>(p.failed), rate, left);
        if (tty_) {
            const int width = 30;
            const int filled = static_cast<int>(width * p.done / p.total);
            std::fprintf(stderr, "\r[%s%s] %s\033[K", std::string(filled, '#').c_str(),
                         std::string(width - filled, '-').c_str(), line);
            if (p.done == p.total)
                std::fputc('\n', stderr);
        } else if (p.done * 10 / p.total > shown_ || p.done == p.total) {
            if (p.done != last_) {
                std::fprintf(stderr, "%s\n", line);
                last_ = p.done;
            }
            shown_ = p.done * 10 / p.total;
        }
    }

private:
    bool quiet_, tty_;
    std::uint64_t shown_ = 0, last_ = ~0ull;
};

int merge(const std::vector<std::string>& args)
{
    std::vector<std::filesystem::path> folders;
    std::filesystem::path out;
    for (std::size_t i = 0; i < args.size(); ++i) {
        if ((args[i] == "-o" || args[i] == "--out") && i + 1 < args.size())
            out = args[++i];
        else if (args[i] == "-o" || args[i] == "--out") {
            std::cerr << "kestrel batch merge: " << args[i] << " needs a file\n";
            return 2;
        } else if (!args[i].empty() && args[i][0] == '-') {
            std::cerr << "kestrel batch merge: unknown option '" << args[i] << "'\n" << usage_text;
            return 2;
        } else
            folders.emplace_back(args[i]);
    }
    if (folders.empty() || out.empty()) {
        std::cerr << "kestrel batch merge: needs shard folders and -o SUMMARY.csv\n";
        return 2;
    }
    try {
        kestrel::write_atomic(out, kestrel::merge_shards(folders));
    } catch (const std::exception& e) {
        std::cerr << e.what() << "\n";
        return 1;
    }
    std::printf("merged %zu shards into %s\n", folders.size(), out.string().c_str());
    return 0;
}

} // namespace

int command_batch(const std::vector<std::string>& given)
{
    if (!given.empty() && given[0] == "merge")
        return merge({given.begin() + 1, given.end()});
    // -j4 as make takes it.
    std::vector<std::string> args;
    for (const auto& a : given) {
        if (a.size() > 2 && a.rfind("-j", 0) == 0) {
            args.push_back("-j");
            args.push_back(a.substr(2));
        } else
            args.push_back(a);
    }
    std::vector<std::filesystem::path> files;
    std::filesystem::path out = "out/batch";
    kestrel::BatchOptions options;
    bool quiet = false, sharded = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const bool has_value = i + 1 < args.size();
        if (args[i] == "--help" || args[i] == "-h") {
            std::cout << usage_text;
            return 0;
        } else if (args[i] == "-j" && has_value) {
            const auto n = whole(args[++i]);
            if (!n || *n < 1 || *n > 4096) {
                std::cerr << "kestrel batch: -j wants a thread count from 1 to 4096, not '" << args[i] << "'\n";
                return 2;
            }
            options.threads = static_cast<unsigned>(*n);
        } else if (args[i] == "--out" && has_value) {
            out = args[++i];
        } else if (args[i] == "--shard" && has_value) {
            const std::string text = args[++i];
            const auto slash = text.find('/');
            const auto k = whole(text.substr(0, slash));
            const auto n = slash == std::string::npos ? std::nullopt : whole(text.substr(slash + 1));
            if (!k || !n || *n < 1 || *n > 100000 || *k < 1 || *k > *n) {
                std::cerr << "kestrel batch: --shard wants K/N with 1 <= K <= N <= 100000, not '" << text << "'\n";
                return 2;
            }
            options.shard = {*k, *n};
            sharded = true;
        } else if (args[i] == "--quiet") {
            quiet = true;
        } else if (args[i] == "-j" || args[i] == "--out" || args[i] == "--shard") {
            std::cerr << "kestrel batch: " << args[i] << " needs a value\n";
            return 2;
        } else if (!args[i].empty() && args[i][0] == '-') {
            std::cerr << "kestrel batch: unknown option '" << args[i] << "'\n" << usage_text;
            return 2;
        } else {
            files.emplace_back(args[i]);
        }
    }
    if (files.empty()) {
        std::cerr << "kestrel batch: no batch file or scripts given\n" << usage_text;
        return 2;
    }

    for (const auto& f : files) {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(f, ec)) {
            std::cerr << f.string() << ": error: cannot open file: "
                      << (std::filesystem::exists(f, ec) ? "not a regular file" : "no such file") << "\n";
            return 1;
        }
    }
    kestrel::Registry registry;
    kestrel::register_builtin_components(registry);
    kestrel::BatchSpec spec;
    std::optional<kestrel::VehicleCache> vehicles;
    try {
        if (files.size() == 1 && kestrel::root_element(files[0]) == "batch")
            spec = kestrel::read_batch(files[0]);
        else
            spec = kestrel::batch_of_scripts(files);
        vehicles.emplace(registry, kestrel::keep_vehicles(spec));
        kestrel::check_batch(spec, registry, *vehicles, options.shard);
    } catch (const kestrel::LoadError& e) {
        std::cerr << e.what() << "\n";
        return 1;
    }

    const std::filesystem::path folder =
        sharded ? out / ("shard-" + std::to_string(options.shard.k) + "-of-" + std::to_string(options.shard.n)) : out;
    // The batch's folder is its own while it flies: a second batch into it fails here, at once.
    std::optional<kestrel::OutputLock> lock;
    try {
        lock.emplace(folder);
    } catch (const std::runtime_error& e) {
        std::cerr << e.what() << "\n";
        return 1;
    }
    options.out = folder;
    ProgressLine progress(quiet);
    options.progress = [&](const kestrel::BatchProgress& p) { progress(p); };
    // Ctrl-C, SIGTERM, SIGHUP: every flight in progress stops at its next step and none starts.
    std::optional<kestrel::InterruptGuard> interrupt(std::in_place);
    options.interrupt = interrupt->flag();
    const kestrel::BatchResult result = kestrel::run_batch(spec, registry, *vehicles, options);
    const std::string signal_name = interrupt->signal_name();
    const int interrupted_exit = interrupt->exit_code();
    interrupt.reset();

    const std::filesystem::path summary = folder / "summary.csv";
    try {
        kestrel::write_atomic(summary, kestrel::summary_header(spec) + kestrel::summary_rows(spec, result));
        if (sharded)
            kestrel::write_shard_record(folder, {kestrel::fingerprint_batch(spec), spec.count(), options.shard.k,
                                                 options.shard.n, !result.interrupted});
    } catch (const std::exception& e) {
        std::cerr << "kestrel batch: " << e.what() << "\n";
        return 1;
    }
    std::map<std::string, std::uint64_t> by_status;
    std::uint64_t finished = 0;
    for (const auto& f : result.flights)
        if (f.finished) {
            ++by_status[kestrel::status_name(f.status)];
            ++finished;
        }
    std::printf("batch      %s: %llu flights", spec.name.c_str(), static_cast<unsigned long long>(spec.count()));
    if (sharded)
        std::printf(", shard %llu/%llu: %zu", static_cast<unsigned long long>(options.shard.k),
                    static_cast<unsigned long long>(options.shard.n), result.flights.size());
    std::printf("\nflown      %llu:", static_cast<unsigned long long>(finished));
    for (const auto& [status, n] : by_status)
        std::printf(" %s %llu", status.c_str(), static_cast<unsigned long long>(n));
    const double wall = result.wall_seconds > 0.0 ? result.wall_seconds : 1e-9;
    std::printf("\nwall time  %.2f s: %.2f flights/s, %.3g steps/s; %zu vehicles loaded\n", result.wall_seconds,
                static_cast<double>(finished) / wall, static_cast<double>(result.steps) / wall, result.vehicle_loads);
    std::printf("summary    %s\n", summary.string().c_str());
    if (result.interrupted) {
        std::cerr << "kestrel batch: interrupted by " << signal_name << ": the summary holds the " << finished
                  << " flights that finished\n";
        return interrupted_exit;
    }
    return by_status["ok"] == finished ? 0 : 3;
}
