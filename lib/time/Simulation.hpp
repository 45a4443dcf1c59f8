#pragma once
// The WCSPH run of one case: the time loop, the formulation chosen once at start, the
// writing of time directories. Applications only build it and call run().
#include "functionObjects/FunctionObject.hpp"
#include "io/CaseSetup.hpp"
#include "io/TimeDirectoryWriter.hpp"
#include "neighbours/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "sph/EquationOfState.hpp"
#include "sph/KernelRegistry.hpp"
#include "sph/PairModel.hpp"
#include "time/PredictorCorrector.hpp"
#include "time/Symplectic.hpp"
#include "time/Verlet.hpp"
#include "time/TimeStepControl.hpp"

#include <iosfwd>
#include <memory>
#include <optional>

namespace marea {

struct DomainBounds {
    std::vector<double> min, max;
    std::vector<std::uint8_t> periodic; // per axis; empty: none
};

struct RunSummary {
    double endTime = 0.0;
    long long steps = 0;
    int writes = 0;
    double wallSeconds = 0.0;
};

template <int Dim>
class Simulation {
public:
    // freshStart: particles come from particles.h5 and take the initial fields of 0/;
    // otherwise they are a restart state at startTime.
    Simulation(const CaseSetup& setup, ParticleSet<Dim> particles, const DomainBounds& domain,
               double startTime, long long startStep, bool freshStart);

    RunSummary run(std::ostream& log);

    const ParticleSet<Dim>& particles() const { return particles_; }

private:
    void evaluateRates(RateFields<Dim>& rates);
    void updatePressure();
    void initialiseWallDensity();
    void checkParticles() const;
    double maxFluidSpeed() const;
    void write(std::ostream& log);
    void printHeader(std::ostream& log) const;

    const CaseSetup& setup_;
    ParticleSet<Dim> particles_;
    Vector<Dim> domainMin_, domainMax_;
    AnyKernel<Dim> kernel_;
    AnyViscosity viscosity_;
    AnyEquationOfState eos_;
    PairModel<Dim> model_;
    CellList<Dim> cells_;
    RateFields<Dim> rates_;
    std::variant<PredictorCorrector<Dim>, Symplectic<Dim>, Verlet<Dim>> integrator_;
    TimeStepInputs stepInputs_;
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
