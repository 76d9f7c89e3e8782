// kestrel run: load a script, fly it, write its outputs and print a one-screen summary.
#include "commands.h"

#include "script/checkpoint.h"
#include "components/registry.h"
#include "script/runner.h"
#include "xml/document.h"
#include "xml/error.h"

#include <charconv>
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

} // namespace

int command_run(const std::vector<std::string>& args)
{
    std::string script;
    std::filesystem::path out_dir = "out";
    kestrel::RunOptions options;
    kestrel::ScenarioEdits edits;
    std::filesystem::path resume_file;
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "--out" && i + 1 < args.size())
            out_dir = args[++i];
        else if (args[i] == "--save-at" && i + 2 < args.size()) {
            options.save_at = seconds(args[i + 1]);
            if (!options.save_at) {
                std::cerr << "kestrel run: --save-at wants a time in seconds, not '" << args[i + 1] << "'\n";
                return 2;
            }
            options.save_file = args[i + 2];
            i += 2;
        } else if (args[i] == "--set" && i + 1 < args.size()) {
            if (!parse_set(args[++i], edits))
                return 2;
        } else if (args[i] == "--resume" && i + 1 < args.size())
            resume_file = args[++i];
        else if (args[i] == "--help") {
            std::cout << "usage: kestrel run [SCRIPT] [--out DIR] [--set PATH=VALUE]... [--save-at T FILE] [--resume FILE]\n"
                         "  --set PATH=VALUE  set a script or aircraft value first, as a batch sweep does: PATH as in\n"
                         "                    schemas/batch.md (script/initial/height, aircraft/mass/total), VALUE a\n"
                         "                    number with an optional unit (\"800 kg\")\n"
                         "  --save-at T FILE  write a checkpoint at simulated time T [s] and fly on\n"
                         "  --resume FILE     go on from a checkpoint (its script unless SCRIPT is given)\n"
                         "exit status: 0 flown, 1 bad input, 2 bad usage, 3 the run failed (outputs kept as\n"
                         "NAME.partial.csv), 4 the aircraft exceeded a <limits> entry and the flight ended there\n";
            return 0;
        } else if (!args[i].empty() && args[i][0] == '-') {
            std::cerr << "kestrel run: unknown option '" << args[i] << "'\n";
            return 2;
        } else if (script.empty())
            script = args[i];
        else {
            std::cerr << "kestrel run: more than one script given\n";
            return 2;
        }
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
    try {
        result = kestrel::run_scenario(*scenario, *sim, out_dir, &std::cerr, options);
    } catch (const std::runtime_error& e) {
        std::cerr << e.what() << "\n";
        return 3;
    }
    if (!result.ok) {
        std::cerr << scenario->file.string() << ": error: the run stopped at t = " << sim->time()
                  << " s: " << result.failure << "\n";
        for (const auto& p : result.outputs)
            std::cerr << "  incomplete output kept as " << p.string() << "\n";
        return 3;
    }
    summary(*scenario, *sim, result);
    if (!result.limit.empty()) {
        const bool ended = scenario->on_limit == kestrel::LimitAction::end;
        std::printf("limit      %s%s\n", result.limit.c_str(), ended ? ": the flight ended there" : " (flown on)");
        if (ended)
            return 4;
    }
    return 0;
}
