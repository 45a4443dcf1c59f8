#pragma once
// SIGINT, SIGTERM and SIGUSR1 during a run: the first asks the time loop to finish its step,
// write the current time and end normally; a second one ends the process at once (the time
// directory being written, if any, is only ever a hidden temporary, so nothing half-written
// is left under a time name). SIGUSR1 is for parallel runs: mpirun passes it on to every
// process and waits, where it follows a SIGTERM with SIGKILL about a second later.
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
