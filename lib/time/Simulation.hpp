#pragma once
// The WCSPH run of one case: the time loop, the formulation chosen once at start, the
// writing of time directories. Applications only build it and call run().
#include "case/CaseSetup.hpp"
#include "formats/TimeDirectoryWriter.hpp"
#include "formulation/Formulation.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "neighbours/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "particles/Reordering.hpp"
#include "time/IntegratorRegistry.hpp"
#include "time/TimeStepControl.hpp"

#include <chrono>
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

template <int Dim>
class Simulation {
public:
    // freshStart: particles come from particles.h5 and take the initial fields of 0/;
    // otherwise they are a restart state at startTime.
    Simulation(const CaseSetup& setup, ParticleSet<Dim> particles, const DomainBounds& domain, double startTime,
               long long startStep, bool freshStart);

    RunSummary run(std::ostream& log);

    // For benchmarks: `steps` time steps from the current state with no output, no function
    // objects and no log. The phase times count from the call.
    RunSummary runSteps(long long steps);

    // Writes the current state as a time directory (for timing the output).
    void writeTime(std::ostream& log);

    const ParticleSet<Dim>& particles() const { return particles_; }
    const Formulation<Dim>& formulation() const { return formulation_; }
    const IntegratorChoice& integrator() const { return integratorChoice_; }

private:
    void advance(double dt);
    void reorderParticles();
    void writeLastGoodState(double time, long long step, std::ostream& log);
    void evaluateRates(RateFields<Dim>& rates);
    void updatePressure();
    void checkParticles() const;
    void buildCells();
    double maxFluidSpeed() const;
    void write(std::ostream& log);

    const CaseSetup& setup_;
    ParticleSet<Dim> particles_;
    Vector<Dim> domainMin_, domainMax_;
    Formulation<Dim> formulation_;
    IntegratorChoice integratorChoice_;
    CellList<Dim> cells_;
    RateFields<Dim> rates_;
    AnyIntegrator<Dim> integrator_;
    TimeStepInputs stepInputs_;
    ControlSettings control_; // may change during the run (runTimeModifiable)
    PhaseSeconds phases_;
    Reordering<Dim> reordering_;
    std::vector<double> scratch_;
    WallFields<Dim> walls_;
    double time_;
    long long step_;
    double deltaT_;
    const char* criterion_ = "deltaT";
    std::optional<TimeDirectoryWriter> writer_;
    std::vector<std::unique_ptr<FunctionObject<Dim>>> functions_;
    int writes_ = 0;
    double lastWrittenTime_ = -1.0;
};

} // namespace marea
