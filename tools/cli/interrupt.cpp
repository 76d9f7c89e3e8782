#include "interrupt.h"

#include <csignal>

namespace kestrel {
namespace {

// A signal handler reaches no object, so the flag is the process's: one command runs per process.
std::atomic<bool> requested{false};
std::atomic<int> which{0};

extern "C" void on_signal(int s)
{
    which.store(s);
    requested.store(true);
}

constexpr int handled[] = {SIGINT, SIGTERM, SIGHUP};

} // namespace

InterruptGuard::InterruptGuard()
{
    for (int s : handled)
        std::signal(s, on_signal);
    std::signal(SIGXFSZ, SIG_IGN);
}

InterruptGuard::~InterruptGuard()
{
    for (int s : handled)
        std::signal(s, SIG_DFL);
    std::signal(SIGXFSZ, SIG_DFL);
}

const std::atomic<bool>* InterruptGuard::flag() const { return &requested; }

int InterruptGuard::signal() const { return which.load(); }

std::string InterruptGuard::signal_name() const
{
    switch (which.load()) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "a signal";
    }
}

} // namespace kestrel
