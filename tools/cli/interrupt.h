// Ctrl-C, SIGTERM and SIGHUP for the commands that fly: while an InterruptGuard lives, these signals
// set a flag that the runs poll at each step (RunOptions::interrupt), so a run ends between two rows with
// its outputs whole, and the command says so and exits 128 + the signal's number. SIGXFSZ (a file-size
// limit) is ignored meanwhile, so that a write past the limit fails and is reported instead of killing
// the process. The library installs no handler of its own.
#pragma once

#include <atomic>
#include <string>

namespace kestrel {

class InterruptGuard {
public:
    InterruptGuard();
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;

    const std::atomic<bool>* flag() const;
    // The signal that set the flag (0 for none), its name ("SIGINT") and the exit code it asks for.
    int signal() const;
    std::string signal_name() const;
    int exit_code() const { return 128 + signal(); }
};

} // namespace kestrel
