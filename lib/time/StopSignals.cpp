#include "time/StopSignals.hpp"

#include <atomic>
#include <csignal>
#include <cstdlib>

namespace marea {

namespace {
std::atomic<int> received{0};
using Handler = void (*)(int);
Handler previousInt = SIG_DFL, previousTerm = SIG_DFL, previousUsr1 = SIG_DFL;

extern "C" void onStopSignal(int number)
{
    if (received.exchange(number) != 0) std::_Exit(128 + number); // the second one: stop now
}
} // namespace

StopSignals::StopSignals()
{
    received = 0;
    previousInt = std::signal(SIGINT, onStopSignal);
    previousTerm = std::signal(SIGTERM, onStopSignal);
    previousUsr1 = std::signal(SIGUSR1, onStopSignal);
}

StopSignals::~StopSignals()
{
    std::signal(SIGINT, previousInt);
    std::signal(SIGTERM, previousTerm);
    std::signal(SIGUSR1, previousUsr1);
}

bool StopSignals::requested()
{
    return received.load() != 0;
}
int StopSignals::signal()
{
    return received.load();
}

} // namespace marea
