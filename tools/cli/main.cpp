// kestrel: the command line of the Kestrel flight dynamics engine.
#include "commands.h"

#include <iostream>
#include <string>
#include <vector>

namespace {

void usage(std::ostream& out)
{
    out << "usage: kestrel COMMAND [ARGS]\n"
           "\n"
           "commands:\n"
           "  run [SCRIPT] [--out DIR]     fly a script (default: the bundled default scenario),\n"
           "                               write its CSV outputs under DIR (default: out/)\n"
           "  signals FILE                 list every signal of an aircraft or script, with its SI unit\n"
           "  compare RUN.csv REF.csv ...  compare an output with a reference (kestrel compare --help)\n"
           "  trim SCRIPT [--fly SECONDS | --sweep NAME=FROM:TO:STEP -o FILE.csv]\n"
           "                               trim a script's aircraft per its <trim> and print the result,\n"
           "                               or trim at every point of a sweep into a CSV file\n"
           "  batch BATCH.xml|SCRIPT...    fly a sweep, a dispersion or several scripts on every core, with a\n"
           "                               summary CSV (kestrel batch --help); batch merge joins shards\n"
           "  report RUN.csv [REF.csv ...] -o REPORT.html\n"
           "                               one HTML page: errors, verdict and plots (kestrel report --help)\n"
           "  plot FILE.csv [REF.csv ...] --y COL -o OUT.svg|OUT.png\n"
           "                               one plot as SVG or PNG (kestrel plot --help)\n"
           "  validate FILE...             load aircraft and scripts without flying, list every error\n";
}

} // namespace

int main(int argc, char** argv)
{
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        usage(args.empty() ? std::cerr : std::cout);
        return args.empty() ? 2 : 0;
    }
    const std::string command = args[0];
    args.erase(args.begin());
    try {
        if (command == "run")
            return command_run(args);
        if (command == "signals")
            return command_signals(args);
        if (command == "compare")
            return command_compare(args);
        if (command == "trim")
            return command_trim(args);
        if (command == "batch")
            return command_batch(args);
        if (command == "report")
            return command_report(args);
        if (command == "plot")
            return command_plot(args);
        if (command == "validate")
            return command_validate(args);
    } catch (const std::exception& e) {
        // Every expected failure is reported by the commands; this is the last line of defence.
        std::cerr << "kestrel: error: " << e.what() << "\n";
        return 1;
    }
    std::cerr << "kestrel: unknown command '" << command << "'\n";
    usage(std::cerr);
    return 2;
}
