#pragma once
// The WCSPH state of one case and how it advances: the formulation chosen once at start,
// the rates, one time step, the writing of the current state. When to step, write and stop
// is RunTime's (time/RunTime.hpp).
#include "case/CaseSetup.hpp"
#include "formats/TimeDirectoryWriter.hpp"
#include "formulation/Formulation.hpp"
#include "neighbours/CellList.hpp"
#include "parallel/AnyDomain.hpp"
#include "particles/ParticleRemoval.hpp"
#include "particles/ParticleSet.hpp"
#include "particles/Reordering.hpp"
#include "time/Damping.hpp"
#include "time/FluidBounds.hpp"
#include "time/IntegratorRegistry.hpp"
#include "time/TimeStepControl.hpp"
#include "time/WallMotion.hpp"

#include <chrono>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <optional>

namespace marea {

struct DomainBounds {
    std::vector<double> min, max;
    std::vector<std::uint8_t> periodic; // per axis; empty: none
};

// Wall-clock seconds spent in each part of a run, for the benchmark.
struct PhaseSeconds {
    double neighbourSearch = 0.0; // cell list build
    double pairLoops = 0.0;       // rates, wall model, density filter
    double output = 0.0;          // time directories
};

// The pairs the pair loop evaluated on this process: each owned fluid particle with its neighbours
// within the support (walls included), summed over the rate evaluations, and the owned fluid
// particles visited, so that pairs / fluidVisits is the mean neighbour count.
struct PairCount {
    std::uint64_t pairs = 0;
    std::uint64_t fluidVisits = 0;
};

struct RunSummary {
    double endTime = 0.0;
    long long steps = 0;
    int writes = 0;
    double wallSeconds = 0.0;
    PhaseSeconds phases;
};

// Adds the seconds of its own lifetime to a counter.
class PhaseTimer {
public:
    explicit PhaseTimer(double& counter) : counter_(counter), start_(std::chrono::steady_clock::now()) {}
    ~PhaseTimer() { counter_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
    PhaseTimer(const PhaseTimer&) = delete;
    PhaseTimer& operator=(const PhaseTimer&) = delete;

private:
    double& counter_;
    std::chrono::steady_clock::time_point start_;
};

// What a state.h5 keeps beyond the particles, for an exact restart (see StateFile.hpp).
struct StateRecord {
    long long writeIndex = -1;
    std::uint64_t particlesFingerprint = 0;
};

template <int Dim>
class Simulation {
public:
    // freshStart: particles come from particles.h5 and take the initial fields of 0/;
    // otherwise they are a restart state at startTime.
    Simulation(const CaseSetup& setup, ParticleSet<Dim> particles, const DomainBounds& domain, double startTime,
               long long startStep, bool freshStart);

    // A restart: the integrator takes up the history state.h5 kept (Verlet's fields one step
    // back and its step count), so that it goes on as if the run had not stopped.
    void resumeIntegrator(const StateFileData& state);

    // The rates of the current state, which the first step starts from.
    void evaluateStartRates() { evaluateRates(rates_); }

    // The time step the state allows under `control` (fixed deltaT, or the smallest of the
    // limits) and the criterion that set it; remembers the limits for the failure hint.
    TimeStepChoice timeStep(const ControlSettings& control);

    // One step of dt; throws RunError when a particle left the domain or a value is not finite.
    void advance(double dt);

    // After a failed step: the particles as they were before it, at that time and step.
    void restoreStepStart(double time, long long step);

    // Puts the clock exactly on a time the step was shortened to reach (an end or write time).
    void landOn(double time) { time_ = time; }
    // system/controlDict's reorderEvery, which may change during the run.
    void setReorderEvery(int steps) { reorderEvery_ = steps; }
    // system/controlDict's particlesLeavingDomain: drop (else a particle that leaves stops the run).
    void setDropLeavingParticles(bool drop) { dropLeaving_ = drop; }
    // The fluid particles dropped by the last step, and since the start of this run.
    std::size_t droppedLastStep() const { return droppedLastStep_; }
    std::size_t droppedTotal() const { return droppedTotal_; }
    // The fluid particles of every process after the last drop.
    std::size_t fluidLeft() const { return fluidLeft_; }

    double time() const { return time_; }
    long long step() const { return step_; }
    // This process's particles (with a domain decomposition: its own and its ghosts).
    const ParticleSet<Dim>& particles() const { return particles_; }
    // Every process's particles, as a serial run holds them, on the master (by id; the other
    // processes get an empty set); the particles themselves in a serial run. Collective.
    const ParticleSet<Dim>& allParticles();
    const Communicator& communicator() const { return domain_.communicator(); }
    // The processes' owned and ghost particles, for the log (empty in a serial run). Collective.
    std::string describeDecomposition() { return domain_.describe(particles_); }
    // The same at the run's end, after how often the particles moved between processes (empty in
    // a serial run). Collective.
    std::string decompositionSummary(long long steps) { return domain_.summary(particles_, steps); }
    // The seconds spent in MPI calls since Communicator::secondsInCalls() read `since`, on the
    // master and over the processes, for the log (empty in a serial run). Collective.
    std::string callSeconds(double since) const { return domain_.callSeconds(since); }
    const PhaseSeconds& phases() const { return phases_; }
    const PairCount& pairCount() const { return pairCount_; }

    // Writes the current state as the time directory `timeName`.
    void writeState(TimeDirectoryWriter& writer, const std::string& timeName, const StateRecord& record);

    // For benchmarks: `steps` time steps from the current state with no output, no function
    // objects and no log. The phase times count from the call.
    RunSummary runSteps(long long steps);

    // Writes the current state as a time directory (for timing the output).
    void writeTime(std::ostream& log);

    const Formulation<Dim>& formulation() const { return formulation_; }
    const IntegratorChoice& integrator() const { return integratorChoice_; }

private:
    void reorderParticles();
    void evaluateRates(RateFields<Dim>& rates);
    void wrapFluid();
    void updatePressure();
    void shiftParticles(double dt);
    void dropLeavingParticles();
    void checkParticles() const;
    std::optional<std::string> fixedStepHint() const;
    [[noreturn]] void failEverywhere(const std::optional<std::string>& localMessage) const;
    void failIfAny(const std::optional<std::string>& localMessage) const;

    // Every per-particle field that lives from one step to the next (the rates of the last
    // evaluation start the next one): f(field) for each, in one order on every process.
    auto stateFields();
    // The fields the pair sums read of a neighbour, which its ghosts take from their owners
    // before each evaluation (the positions aside, which the domain places itself).
    auto ghostFields();
    void buildCells();
    // The list the walls' passes sum the fluid from: of the fluid alone where one of the models
    // asked for it, in 3D (sph/walls/WallModel.hpp), else the full one.
    const CellList<Dim>& fluidCells() const { return fluidCells_ ? *fluidCells_ : cells_; }
    double maxFluidSpeed() const;
    // Puts the walls of constant/motionProperties where they are at time t (from wallTime_).
    void moveWallsTo(double t);

    const CaseSetup& setup_;
    ParticleSet<Dim> particles_;
    FluidBounds<Dim> bounds_;
    Formulation<Dim> formulation_;
    IntegratorChoice integratorChoice_;
    AnyDomain<Dim> domain_; // the processes the particles are spread over, and their ghosts
    CellList<Dim> cells_;
    // The fluid alone ([0, fluidCount): owned and ghost fluid) in cells_'s cells and window,
    // selected from it after each build; only in 3D while a model sums the fluid around the walls
    // (at a fresh start, every evaluation).
    std::optional<CellList<Dim>> fluidCells_;
    RateFields<Dim> rates_;
    AnyIntegrator<Dim> integrator_;
    TimeStepInputs stepInputs_;
    int reorderEvery_;
    long long lastReorder_ = 0; // the step of the last reordering (the first run of steps counts from 0)
    PhaseSeconds phases_;
    PairCount pairCount_;
    Reordering<Dim> reordering_;
    std::vector<double> scratch_;
    ShiftScratch<Dim> shifts_; // particle shifting's, per fluid particle
    bool dropLeaving_ = false;
    std::optional<WallMotion<Dim>> wallMotion_;
    Damping<Dim> damping_;
    double wallTime_ = 0.0; // the time the moving walls are at
    ParticleRemoval removal_;
    std::vector<std::uint8_t> leaving_;
    std::size_t droppedLastStep_ = 0, droppedTotal_ = 0, fluidLeft_ = 0;
    WallFields<Dim> walls_;
    double time_;
    long long step_;
    double deltaT_;                             // the last step's
    std::optional<TimeStepChoice> fixedOver_;   // the limit a fixed deltaT exceeds, for the failure hint
    double fixedDeltaT_ = 0.0;                  // that deltaT, as system/controlDict gives it
    std::optional<TimeDirectoryWriter> writer_; // writeTime's
};

} // namespace marea
