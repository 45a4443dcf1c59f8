#pragma once
// The run's clock and its controls, in the spirit of OpenFOAM's Time: the time loop, when to
// write (WriteSchedule) and the writing, stopAt, runTimeModifiable (ControlDictWatcher), the
// stop signals, the function objects and the log (step lines with the time step's criterion
// and an estimate of the time left, ExecutionTime as CPU seconds and ClockTime as wall-clock
// seconds). The Simulation does the physics: the time step it allows, advancing, the state.
//
//     RunTime<Dim> runTime(setup, simulation, start, log);
//     while (runTime.loop()) runTime.step();
//     runTime.end();
#include "case/CaseSetup.hpp"
#include "core/ThreadFollower.hpp"
#include "formats/TimeDirectoryWriter.hpp"
#include "functionObjects/DatFile.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "time/ControlDictWatcher.hpp"
#include "time/Simulation.hpp"
#include "time/StopSignals.hpp"
#include "time/WriteSchedule.hpp"

#include <chrono>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace marea {

// What the run starts from beyond the particles: what state.h5 kept, and the command line.
struct RunStart {
    bool fresh = true;                      // from the initial fields of 0/
    long long writeIndex = -1;              // the write schedule's index kept in state.h5; -1: none
    std::uint64_t particlesFingerprint = 0; // of the constant/particles.h5 the run started from
    std::string commandLine;                // for the log's Exec line
    bool followFreeCores = false;           // fewer threads while other processes hold cores (core/ThreadFollower.hpp)
};

template <int Dim>
class RunTime {
public:
    // Builds the function objects (which validates them; their files open here) and prints
    // the run's header.
    RunTime(const CaseSetup& setup, Simulation<Dim>& simulation, const RunStart& start, std::ostream& log);

    // True while the run goes on: before endTime, no stopAt, no stop signal. The first call
    // starts the run (the start rates, the function objects at the start time, the initial
    // state for ParaView).
    bool loop();

    // One time step: its size, the step (a failed one writes the state before it and
    // rethrows), the function objects, the log line, the write when due, the stop signals and
    // a changed system/controlDict.
    void step();

    // The final write when the run stopped between writes, the function objects' end, the
    // closing lines of the log.
    RunSummary end();

    double time() const { return simulation_.time(); }

private:
    void start();
    void executeFunctions();
    void stopOnRequestOfFunctions();
    bool master() const;
    void write();
    void purge();
    void report(double dt);
    void reportDropped();
    void printTimeShares(const RunSummary& summary) const;
    void warnFixedStep();
    void followFreeCores(double clock);
    double clockSeconds() const;

    const CaseSetup& setup_;
    Simulation<Dim>& simulation_;
    std::ostream& log_;
    RunStart start_;
    ControlSettings control_; // may change during the run (runTimeModifiable)
    TimeDirectoryWriter writer_;
    std::optional<WriteSchedule> schedule_;
    ControlDictWatcher watcher_;
    StopSignals signals_;
    std::vector<std::unique_ptr<FunctionObject<Dim>>> functions_;
    DatFile dropped_; // postProcessing/droppedParticles/, with particlesLeavingDomain: drop
    std::chrono::steady_clock::time_point wallStart_;
    bool started_ = false;
    double startTime_ = 0.0;
    long long firstStep_ = 0;
    double lastReport_ = -1.0;
    // Where the clock time went, for the summary at the end (besides Simulation::phases()).
    double startSeconds_ = 0.0;             // from construction to the first step: header, first rates, initial state
    PhaseSeconds startPhases_;              // the simulation's phases by then
    double startCallSeconds_ = 0.0;         // this process's seconds in MPI calls by then
    double functionSeconds_ = 0.0;          // function objects during the steps
    std::optional<ThreadFollower> threads_; // with RunStart::followFreeCores

    const char* criterion_ = "deltaT";
    std::string stopReason_; // why the run stops before its end time; empty: it does not
    bool writeAtStop_ = true;
    int writes_ = 0;
    double lastWrittenTime_ = -1.0;
};

} // namespace marea
