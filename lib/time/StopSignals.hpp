#pragma once
// SIGINT and SIGTERM during a run: the first asks the time loop to finish its step, write
// the current time and end normally; a second one ends the process at once (the time
// directory being written, if any, is only ever a hidden temporary, so nothing half-written
// is left under a time name).
namespace marea {

class StopSignals {
public:
    StopSignals();  // installs the handlers
    ~StopSignals(); // restores the previous ones
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

    static bool requested();
    static int signal(); // the signal received, 0 when none
};

} // namespace marea
