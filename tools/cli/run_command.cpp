// kestrel run: load a script, fly it, write its outputs and print a one-screen summary.
#include "commands.h"

#include "cli_args.h"
#include "interrupt.h"

#include "script/checkpoint.h"
#include "components/registry.h"
#include "io/csv_writer.h"
#include "script/runner.h"
#include "xml/document.h"
#include "xml/error.h"

#include <unistd.h>

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>

namespace {

constexpr double ft = 0.3048;
constexpr double deg = std::numbers::pi / 180.0;

void summary(const kestrel::Scenario& s, kestrel::Simulation& sim, const kestrel::RunResult& r)
{
    const auto& c = sim.vehicle().core;
    const double rtf = r.wall_seconds > 0.0 ? r.simulated_time / r.wall_seconds : 0.0;
    std::printf("script     %s\n           %s\n", s.file.string().c_str(), s.name.c_str());
    std::printf("vehicle    %s (%s)\n", sim.vehicle().name.c_str(), sim.vehicle().file.string().c_str());
    std::printf("run        %.3f s simulated in %llu RK4 steps of %g s\n", r.simulated_time,
                static_cast<unsigned long long>(r.steps), s.step);
    std::printf("wall time  %.4f s, %.0f times real time\n", r.wall_seconds, rtf);
    std::printf("final      t = %.3f s  lat %.6f deg  lon %.6f deg  height %.2f ft (%.2f m)\n", sim.time(),
                sim.signal(c.lat) / deg, sim.signal(c.lon) / deg, sim.signal(c.height) / ft, sim.signal(c.height));
    std::printf("           velocity NED %.3f %.3f %.3f ft/s  airspeed %.2f kt  Mach %.4f\n", sim.signal(c.vel_ned[0]) / ft,
                sim.signal(c.vel_ned[1]) / ft, sim.signal(c.vel_ned[2]) / ft, sim.signal(c.true_airspeed) * 3600.0 / 1852.0,
                sim.signal(c.mach));
    std::printf("           attitude roll %.3f pitch %.3f yaw %.3f deg\n", sim.signal(c.roll) / deg,
                sim.signal(c.pitch) / deg, sim.signal(c.yaw) / deg);
    for (std::size_t i = 0; i < r.outputs.size(); ++i)
        std::printf("%s %s\n", i == 0 ? "outputs   " : "          ", r.outputs[i].string().c_str());
}

} // namespace

std::optional<double> seconds(const std::string& text)
{
    double v = 0.0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v))
        return std::nullopt;
    return v;
}

namespace {

// "--set aircraft/mass/total=800 kg": an edit of the script (script/…) or of its aircraft (aircraft/…).
bool parse_set(const std::string& arg, kestrel::ScenarioEdits& edits)
{
    const auto eq = arg.find('=', arg.rfind(']') == std::string::npos ? 0 : arg.rfind(']'));
    if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size()) {
        std::cerr << "kestrel run: --set wants PATH=VALUE, not '" << arg << "'\n";
        return false;
    }
    kestrel::XmlEdit e;
    e.path = arg.substr(0, eq);
    std::string value = arg.substr(eq + 1);
    if (const auto space = value.find(' '); space != std::string::npos) {
        e.unit = value.substr(value.find_first_not_of(' ', space));
        value.resize(space);
    }
    e.value = value;
    e.origin_file = "--set";
    e.origin_element = "'" + arg + "'";
    if (!kestrel::parse_number(e.value)) {
        std::cerr << "kestrel run: --set " << arg << ": '" << e.value << "' is not a finite number\n";
        return false;
    }
    const std::string root = e.path.substr(0, e.path.find_first_of("/@#["));
    if (root != "script" && root != "aircraft") {
        std::cerr << "kestrel run: --set " << arg << ": the path must start with script/ or aircraft/\n";
        return false;
    }
    (root == "script" ? edits.script : edits.aircraft).push_back(std::move(e));
    return true;
}

// On a terminal, a run longer than two seconds shows how far it has got, redrawn in place twice a second.
class ProgressLine {
public:
    ProgressLine() : tty_(isatty(STDERR_FILENO) == 1), start_(std::chrono::steady_clock::now()) {}
    void operator()(double t, double end)
    {
        if (!tty_)
            return;
        const auto now = std::chrono::steady_clock::now();
        const double wall = std::chrono::duration<double>(now - start_).count();
        if (wall < 2.0 || now - last_ < std::chrono::milliseconds(500))
            return;
        last_ = now;
        shown_ = true;
        const double rate = t > 0.0 ? wall / t : 0.0;
        std::fprintf(stderr, "\rt = %.3f s of %.3f s (%.1f %%), %.0f s left\033[K", t, end,
                     end > 0.0 ? 100.0 * t / end : 0.0, rate * (end - t));
    }
    void done()
    {
        if (shown_)
            std::fputs("\r\033[K", stderr);
    }

private:
    bool tty_, shown_ = false;
    std::chrono::steady_clock::time_point start_, last_{};
};

const char* const run_usage =
    "usage: kestrel run [SCRIPT] [--out DIR] [--set PATH=VALUE]... [--save-at T FILE] [--resume FILE]\n"
    "  --out DIR         where the outputs go (default out/); another run writing there is refused\n"
    "  --set PATH=VALUE  set a script or aircraft value first, as a batch sweep does: PATH as in\n"
    "                    schemas/batch.md (script/initial/height, aircraft/mass/total), VALUE a\n"
    "                    number with an optional unit (\"800 kg\")\n"
    "  --save-at T FILE  write a checkpoint at simulated time T [s] and fly on\n"
    "  --resume FILE     go on from a checkpoint (its script unless SCRIPT is given)\n"
    "exit status: 0 flown, 1 bad input, 2 bad usage, 3 the run failed (outputs kept as\n"
    "NAME.partial.csv), 4 the aircraft exceeded a <limits> entry and the flight ended there,\n"
    "128 + the signal for SIGINT (130), SIGTERM (143) or SIGHUP (129): outputs kept whole as NAME.partial.csv\n";

} // namespace

int command_run(const std::vector<std::string>& args)
{
    std::string script;
    std::filesystem::path out_dir = "out";
    kestrel::RunOptions options;
    kestrel::ScenarioEdits edits;
    std::filesystem::path resume_file;
    try {
        kestrel::ArgReader r(args);
        while (r.next()) {
            const std::string& arg = r.arg();
            if (arg == "--help" || arg == "-h") {
                std::cout << run_usage;
                return 0;
            } else if (arg == "--out") {
                out_dir = r.value();
                if (out_dir.empty())
                    throw kestrel::UsageError("--out needs a folder (\"\" would write into the current one; say --out .)");
            } else if (arg == "--save-at") {
                const std::string t = r.value();
                options.save_at = seconds(t);
                if (!options.save_at)
                    throw kestrel::UsageError("--save-at wants a time in seconds, not '" + t + "'");
                options.save_file = r.value();
            } else if (arg == "--set") {
                if (!parse_set(r.value(), edits))
                    return 2;
            } else if (arg == "--resume") {
                resume_file = r.value();
            } else if (r.is_option()) {
                throw kestrel::UsageError("unknown option '" + r.given() + "'");
            } else if (script.empty()) {
                script = arg;
            } else {
                throw kestrel::UsageError("more than one script given");
            }
        }
    } catch (const kestrel::UsageError& e) {
        std::cerr << "kestrel run: " << e.what() << " (kestrel run --help)\n";
        return 2;
    }
    std::optional<kestrel::Scenario> scenario;
    std::optional<kestrel::Simulation> sim;
    kestrel::Checkpoint checkpoint;
    try {
        if (script.empty())
            script = resume_file.empty() ? KESTREL_DEFAULT_SCRIPT : kestrel::checkpoint_script(resume_file).string();
        kestrel::Registry registry;
        kestrel::register_builtin_components(registry);
        scenario = kestrel::load_scenario(script, registry, edits);
        sim.emplace(scenario->vehicle, scenario->environment, scenario->step);
        if (!resume_file.empty()) {
            std::cerr << "resuming from " << std::filesystem::absolute(resume_file).string() << "\n";
            checkpoint = kestrel::read_checkpoint(resume_file, *scenario, *sim);
            options.resume = &checkpoint;
        }
    } catch (const kestrel::LoadError& e) {
        std::cerr << e.what() << "\n";
        return 1;
    }
    for (const auto& note : scenario->notes)
        std::cerr << note << "\n";
    // The checkpoint being resumed is an input too: no output may overwrite it.
    for (const auto& o : scenario->outputs) {
        std::error_code ec;
        const auto path = out_dir / o.file;
        if (!resume_file.empty() && (std::filesystem::equivalent(path, resume_file, ec) ||
                                     std::filesystem::equivalent(kestrel::CsvWriter::partial_path(path), resume_file, ec))) {
            std::cerr << "kestrel run: the output " << path.string() << " is the checkpoint being resumed, "
                      << resume_file.string() << "; give another --out\n";
            return 2;
        }
    }
    if (options.save_at) {
        const double from = options.resume ? checkpoint.time : scenario->start_time;
        if (*options.save_at < from || *options.save_at > scenario->end_time()) {
            std::cerr << "kestrel run: --save-at " << *options.save_at << " s is outside the run (" << from << " to "
                      << scenario->end_time() << " s)\n";
            return 2;
        }
        if (const auto taken = kestrel::checkpoint_overwrites(options.save_file, *scenario, out_dir); !taken.empty()) {
            std::cerr << "kestrel run: --save-at " << *options.save_at << " " << options.save_file.string() << ": that is "
                      << taken << "; the checkpoint would overwrite it\n";
            return 2;
        }
        std::cerr << "checkpoint at t = " << *options.save_at << " s to "
                  << std::filesystem::absolute(options.save_file).string() << "\n";
    }

    kestrel::RunResult result;
    {
        const kestrel::InterruptGuard interrupt;
        options.interrupt = interrupt.flag();
        ProgressLine progress;
        options.progress = [&](double t, double end) { progress(t, end); };
        try {
            result = kestrel::run_scenario(*scenario, *sim, out_dir, &std::cerr, options);
        } catch (const std::runtime_error& e) {
            std::cerr << e.what() << "\n";
            return 3;
        }
        progress.done();
        if (result.end == kestrel::RunEnd::interrupted) {
            std::cerr << "kestrel run: interrupted by " << interrupt.signal_name() << " at t = " << sim->time()
                      << " s; every row written is whole, the outputs are kept as:";
            for (const auto& p : result.outputs)
                std::cerr << " " << p.string();
            std::cerr << "\n";
            return interrupt.exit_code();
        }
    }
    if (!result.ok) {
        std::cerr << scenario->file.string() << ": error: the run stopped at t = " << sim->time()
                  << " s: " << result.failure << "\n";
        for (const auto& p : result.outputs)
            std::cerr << "  incomplete output kept as " << p.string() << "\n";
        return 3;
    }
    summary(*scenario, *sim, result);
    int code = 0;
    if (!result.limit.empty()) {
        const bool ended = scenario->on_limit == kestrel::LimitAction::end;
        std::printf("limit      %s%s\n", result.limit.c_str(), ended ? ": the flight ended there" : " (flown on)");
        code = ended ? 4 : 0;
    }
    // The summary is the run's report: one that could not be written (a full stdout) is a failure.
    if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
        std::cerr << "kestrel run: error: cannot write the summary to standard output\n";
        return 3;
    }
    return code;
}
