#include "time/Simulation.hpp"

#include "formats/TimeName.hpp"
#include "functionObjects/FunctionObjects.hpp"
#include "particles/ParticleSetIO.hpp"
#include "sph/FluidRates.hpp"
#include "sph/GeneralisedWall.hpp"
#include "sph/MirroredWallTemperature.hpp"
#include "sph/MlsFilter.hpp"
#include "sph/ShepardFilter.hpp"
#include "sph/SummationDensity.hpp"
#include "time/ControlDictWatcher.hpp"
#include "time/RunError.hpp"
#include "time/RunHeader.hpp"
#include "time/StopSignals.hpp"
#include "time/WriteSchedule.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <ostream>

namespace marea {

namespace {

AnyViscosity makeViscosity(ViscosityModel m)
{
    switch (m) {
    case ViscosityModel::none: return NoViscosity{};
    case ViscosityModel::morris: return MorrisViscosity{};
    case ViscosityModel::artificial: return ArtificialViscosity{};
    case ViscosityModel::morrisArtificial: return MorrisArtificialViscosity{};
    }
    return NoViscosity{};
}

template <int Dim>
std::variant<PredictorCorrector<Dim>, Symplectic<Dim>, Verlet<Dim>> makeIntegrator(const SchemeSettings& s)
{
    switch (s.integrator) {
    case IntegratorType::symplectic: return Symplectic<Dim>{};
    case IntegratorType::verlet: return Verlet<Dim>{s.verletCorrectEvery};
    case IntegratorType::predictorCorrector: break;
    }
    return PredictorCorrector<Dim>{};
}

// Wall particles hold a fixed temperature when their region has one in 0/T; else adiabatic.
template <int Dim>
std::vector<std::uint8_t> conductingWalls(const ParticleSet<Dim>& p, const std::optional<FieldSpec>& T)
{
    std::vector<std::uint8_t> conducts(p.wallCount(), 0);
    if (!T) return conducts;
    for (std::size_t i = p.fluidCount; i < p.size(); ++i) {
        const auto it = T->regions.find(p.regions[static_cast<std::size_t>(p.region[i])].name);
        conducts[i - p.fluidCount] = it != T->regions.end() && it->second.kind != FieldValue::Kind::adiabatic;
    }
    return conducts;
}

template <int Dim> std::array<bool, Dim> periodicAxes(const DomainBounds& domain)
{
    std::array<bool, Dim> out{};
    for (int d = 0; d < Dim; ++d)
        out[static_cast<std::size_t>(d)] =
            static_cast<std::size_t>(d) < domain.periodic.size() && domain.periodic[static_cast<std::size_t>(d)];
    return out;
}

template <int Dim> Vector<Dim> toVector(const std::vector<double>& v)
{
    Vector<Dim> out;
    for (int d = 0; d < Dim; ++d) out[d] = v[static_cast<std::size_t>(d)];
    return out;
}

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start)
{
    return std::chrono::duration<double>(Clock::now() - start).count();
}

} // namespace

template <int Dim>
Simulation<Dim>::Simulation(const CaseSetup& setup, ParticleSet<Dim> particles, const DomainBounds& domain,
                            double startTime, long long startStep, bool freshStart)
    : setup_(setup), particles_(std::move(particles)), domainMin_(toVector<Dim>(domain.min)),
      domainMax_(toVector<Dim>(domain.max)), kernel_(makeKernel<Dim>(setup.schemes.kernel, particles_.h)),
      viscosity_(makeViscosity(setup.schemes.viscosity)), eos_(makeEquationOfState(setup.physics)),
      cells_(domainMin_, domainMax_, std::visit([](const auto& k) { return k.radius(); }, kernel_),
             periodicAxes<Dim>(domain), 2),
      integrator_(makeIntegrator<Dim>(setup.schemes)), control_(setup.control), time_(startTime), step_(startStep),
      deltaT_(setup.control.deltaT)
{
    const auto& s = setup.schemes;
    const auto& phys = setup.physics;
    const double h = particles_.h;
    model_.viscosity = {phys.rho0 * phys.nu, s.alpha, s.beta, phys.c0, h, 0.01 * h * h};
    model_.repulsive = {s.repulsiveCoefficient * phys.c0 * phys.c0, h, 0.5 * particles_.dx};
    model_.wallsInSums = s.walls != WallModel::repulsiveOnly;
    model_.repulsiveWalls = s.walls == WallModel::virtualRepulsive || s.walls == WallModel::repulsiveOnly;
    model_.wallContinuity = s.walls != WallModel::adami;
    model_.xsphEpsilon = s.xsphEpsilon;
    model_.gravity = toVector<Dim>(setup.gravity);
    model_.diffusion = s.diffusion == DiffusionModel::none                ? DensityDiffusion::none
                       : s.diffusion == DiffusionModel::molteniColagrossi ? DensityDiffusion::molteniColagrossi
                                                                          : DensityDiffusion::fourtakas;
    model_.diffusionScale = s.diffusionDelta * h * phys.c0;
    model_.rho0 = phys.rho0;
    model_.eosB = phys.eos == EquationOfStateType::tait ? phys.c0 * phys.c0 * phys.rho0 / phys.gamma
                                                        : phys.c0 * phys.c0 * phys.rho0;
    model_.eosGamma = phys.eos == EquationOfStateType::tait ? phys.gamma : 1.0;
    model_.backgroundPressure = s.transportBackgroundPressure;
    if (model_.transportVelocity()) {
        model_.wallPressureFloor = -s.transportBackgroundPressure;
        // v~ - v comes from a restart's state.h5; a fresh start (or a state written without
        // the transport velocity) starts from v~ = v.
        particles_.transportCorrection.resize(particles_.size(), Vector<Dim>::Zero());
    } else {
        particles_.transportCorrection.clear();
    }
    model_.conduction = s.energy == EnergyModel::conduction;
    if (model_.conduction) {
        model_.conductionScale = 2.0 * *phys.k / *phys.Cv;
    }
    stepInputs_ = {setup.control.maxCo,
                   h,
                   phys.c0,
                   s.viscosity == ViscosityModel::morris || s.viscosity == ViscosityModel::morrisArtificial ? phys.nu
                                                                                                            : 0.0,
                   setup.control.maxDeltaT,
                   model_.conduction ? *phys.k / (phys.rho0 * *phys.Cv) : 0.0};
    rates_.resize(particles_.size());
    walls_.viscousVelocity.assign(particles_.velocity.begin() + static_cast<std::ptrdiff_t>(particles_.fluidCount),
                                  particles_.velocity.end());
    walls_.conducts = conductingWalls(particles_, setup.T);
    if (!particles_.temperature.empty()) // the walls' own temperatures; mirrored each evaluation if chosen
        walls_.conductionTemperature.assign(particles_.temperature.begin() +
                                                static_cast<std::ptrdiff_t>(particles_.fluidCount),
                                            particles_.temperature.end());
    if (freshStart && model_.wallContinuity && model_.wallsInSums) initialiseWallDensity();
    updatePressure();
    // Validated (and their files opened) only once everything else is known to be good.
    functions_ = makeFunctionObjects<Dim>(setup.control.functions, setup.caseDir, startTime,
                                          {particles_.regions, setup.schemes.kernel});
}

template <int Dim> void Simulation<Dim>::updatePressure()
{
    std::visit(
        [&](const auto& e) {
            auto& p = particles_;
            const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static)
            for (std::ptrdiff_t i = 0; i < n; ++i)
                p.pressure[static_cast<std::size_t>(i)] = e.pressure(p.density[static_cast<std::size_t>(i)]);
        },
        eos_);
}

// Wall particles start with the pressure the fluid next to them has, extrapolated along
// gravity (Adami, Hu & Adams 2012), so a hydrostatic start begins in balance.
template <int Dim> void Simulation<Dim>::initialiseWallDensity()
{
    auto& p = particles_;
    buildCells();
    const double rho0 = setup_.physics.rho0;
    std::visit(
        [&](const auto& kernel, const auto& eos) {
            const double radius2 = kernel.radius() * kernel.radius();
            const double restPressure = eos.pressure(rho0);
            for (std::size_t i = p.fluidCount; i < p.size(); ++i) {
                double weight = 0.0, pressure = 0.0;
                cells_.forEachCandidate(p.position[i], [&](std::size_t j, const Vector<Dim>& shift) {
                    if (j >= p.fluidCount) return;
                    const Vector<Dim> rwf = p.position[i] - (p.position[j] + shift);
                    const double r2 = rwf.squaredNorm();
                    if (r2 >= radius2) return;
                    const double w = kernel.value(std::sqrt(r2));
                    weight += w;
                    pressure +=
                        (eos.pressure(p.density[j]) - restPressure + p.density[j] * model_.gravity.dot(rwf)) * w;
                });
                const double gauge = weight > 0.0 ? std::max(pressure / weight, 0.0) : 0.0;
                p.density[i] = eos.gaugeToDensity(gauge);
            }
        },
        kernel_, eos_);
}

// A particle outside the grid would leave the cell list incomplete: never go on with one.
template <int Dim> void Simulation<Dim>::buildCells()
{
    const auto outside = cells_.build(particles_.position);
    if (!outside) return;
    checkParticles(); // names the fluid particle that left
    const std::size_t i = *outside;
    throw RunError(fmt::format("wall particle {} at ({}) lies outside the domain of constant/particles.h5\n"
                               "    hint: widen 'domain' in system/particleDict and run genParticles again",
                               particles_.id[i],
                               fmt::join(particles_.position[i].data(), particles_.position[i].data() + Dim, " ")));
}

template <int Dim> void Simulation<Dim>::checkParticles() const
{
    const auto& p = particles_;
    auto finite = [&](std::size_t i) {
        return p.position[i].allFinite() && p.velocity[i].allFinite() && std::isfinite(p.density[i]);
    };
    auto inside = [&](std::size_t i) {
        bool in = true;
        for (int d = 0; d < Dim; ++d) in = in && p.position[i][d] >= domainMin_[d] && p.position[i][d] <= domainMax_[d];
        return in;
    };
    // Checked every step, so in parallel; the lowest bad index is reported, whatever the threads.
    std::size_t firstBad = p.fluidCount;
#pragma omp parallel for schedule(static) reduction(min : firstBad)
    for (std::ptrdiff_t ii = 0; ii < static_cast<std::ptrdiff_t>(p.fluidCount); ++ii) {
        const std::size_t i = static_cast<std::size_t>(ii);
        if (!finite(i) || !inside(i)) firstBad = std::min(firstBad, i);
    }
    if (firstBad < p.fluidCount) {
        const std::size_t i = firstBad;
        const bool isFinite = finite(i);
        std::string x, v;
        for (int d = 0; d < Dim; ++d) {
            x += fmt::format("{}{:.6g}", d ? " " : "", p.position[i][d]);
            v += fmt::format("{}{:.6g}", d ? " " : "", p.velocity[i][d]);
        }
        throw RunError(fmt::format(
            "particle {} {} at time {:.6g}: position ({}), velocity ({}), density {:.6g}\n"
            "    hint: {}",
            p.id[i], isFinite ? "left the domain" : "has a value that is not finite", time_, x, v, p.density[i],
            isFinite ? "check the walls enclose the fluid, or widen 'domain' in system/particleDict"
                     : "the run became unstable: lower maxCo in system/controlDict, or add artificial viscosity"));
    }
}

template <int Dim> void Simulation<Dim>::evaluateRates(RateFields<Dim>& rates)
{
    {
        const PhaseTimer timer(phases_.neighbourSearch);
        if (cells_.periodic())
            for (std::size_t i = 0; i < particles_.fluidCount; ++i) cells_.wrap(particles_.position[i]);
        buildCells();
    }
    const PhaseTimer timer(phases_.pairLoops);
    if (setup_.schemes.densityEquation == DensityEquation::summation)
        std::visit([&](const auto& kernel) { sumDensity(particles_, cells_, kernel, model_.wallsInSums); }, kernel_);
    updatePressure();
    if (setup_.schemes.walls == WallModel::adami) {
        std::visit(
            [&](const auto& kernel, const auto& eos) {
                updateGeneralisedWalls(particles_, cells_, kernel, eos, model_.gravity, model_.wallPressureFloor,
                                       walls_.viscousVelocity);
            },
            kernel_, eos_);
    }
    if (model_.conduction && setup_.schemes.wallTemperature == WallTemperature::mirrored) {
        std::visit(
            [&](const auto& kernel) {
                mirrorWallTemperatures(particles_, cells_, kernel, walls_.conducts, walls_.conductionTemperature);
            },
            kernel_);
    }
    std::visit(
        [&](const auto& kernel, const auto& viscosity) {
            using Visc = std::decay_t<decltype(viscosity)>;
            computeRates<Dim, std::decay_t<decltype(kernel)>, Visc>(particles_, cells_, kernel, model_, walls_, rates);
        },
        kernel_, viscosity_);
}

template <int Dim> double Simulation<Dim>::maxFluidSpeed() const
{
    double speed2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : speed2)
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(particles_.fluidCount); ++i)
        speed2 = std::max(speed2, particles_.velocity[static_cast<std::size_t>(i)].squaredNorm());
    return std::sqrt(speed2);
}

template <int Dim> void Simulation<Dim>::write(std::ostream& log)
{
    const PhaseTimer timer(phases_.output);
    const std::string name = timeName(time_, control_.timePrecision);
    const StateSnapshot<Dim> state(particles_, time_, deltaT_, step_);
    const TimeDirectoryContent content{vtpOf(particles_, true), vtpOf(particles_, false), state.view()};
    try {
        writer_->write(time_, name, content);
    } catch (const std::runtime_error& e) {
        throw std::runtime_error(fmt::format(
            "{}\n    hint: the run stopped at time {:.9g}, after the last complete write; check that the case "
            "folder is writable, has room, and holds no file named like a time ({}); then restart with "
            "startFrom latestTime",
            e.what(), time_, name));
    }
    ++writes_;
    lastWrittenTime_ = time_;
    fmt::print(log, "    Writing time {}\n", name);
    const int keep = control_.purgeWrite;
    if (keep > 0) {
        const auto& entries = writer_->collection().entries();
        while (static_cast<int>(entries.size()) > keep) writer_->remove(entries.front().timeName);
    }
}

// Between steps, from the cell list of the last evaluation (same positions): particles,
// their rates and the integrator's history move together.
template <int Dim> void Simulation<Dim>::reorderParticles()
{
    const PhaseTimer timer(phases_.neighbourSearch);
    reordering_.compute(cells_, particles_.fluidCount, particles_.size());
    reordering_.apply(particles_);
    reordering_.permute(rates_.acceleration);
    reordering_.permute(rates_.xsph);
    reordering_.permute(rates_.densityRate);
    reordering_.permute(rates_.temperatureRate);
    if (!rates_.backgroundAcceleration.empty()) reordering_.permute(rates_.backgroundAcceleration);
    std::visit([&](auto& integrator) { integrator.permute(reordering_); }, integrator_);
}

template <int Dim> void Simulation<Dim>::advance(double dt)
{
    if (control_.reorderEvery > 0 && step_ % control_.reorderEvery == 0) reorderParticles();
    std::visit(
        [&](auto& integrator) {
            integrator.step(particles_, dt, setup_.physics.rho0, rates_, [&](RateFields<Dim>& r) { evaluateRates(r); });
        },
        integrator_);
    ++step_;
    time_ += dt;
    if (setup_.schemes.densityFilter != DensityFilter::none && step_ % setup_.schemes.filterEvery == 0) {
        const PhaseTimer timer(phases_.pairLoops);
        std::visit(
            [&](const auto& k) {
                if (setup_.schemes.densityFilter == DensityFilter::mls)
                    applyMlsFilter(particles_, cells_, k, model_.wallsInSums, scratch_);
                else
                    applyShepardFilter(particles_, cells_, k, model_.wallsInSums, scratch_);
            },
            kernel_);
    }
    evaluateRates(rates_);
    checkParticles();
}

// A step that failed leaves the particles as they were before it, written as the last good
// state, so the user can look at what went wrong and restart from just before it.
template <int Dim> void Simulation<Dim>::writeLastGoodState(double time, long long step, std::ostream& log)
{
    std::visit([&](const auto& integrator) { integrator.restoreStart(particles_); }, integrator_);
    time_ = time;
    step_ = step;
    updatePressure();
    fmt::print(log, "\n    the step from time {:.9g} failed: writing the state before it\n", time);
    write(log);
}

template <int Dim> RunSummary Simulation<Dim>::run(std::ostream& log)
{
    const auto wallStart = Clock::now();
    printRunHeader(log, setup_, particles_);
    writer_.emplace(setup_.caseDir, setup_.caseName);
    std::optional<WriteSchedule> schedule;
    schedule.emplace(control_, time_, 0.0);
    const auto controlOverrides = setup_.overrides.find("system/controlDict");
    ControlDictWatcher watcher(setup_.caseDir, controlOverrides == setup_.overrides.end() ? std::vector<Override>{}
                                                                                          : controlOverrides->second);
    const StopSignals signals;
    evaluateRates(rates_);

    for (auto& f : functions_) f->execute(particles_, time_, step_);
    fmt::print(log, "Starting time loop\n\n");
    double lastReport = -1.0;
    const double startTime = time_;
    const long long firstStep = step_;
    const char* stopReason = nullptr;
    bool writeAtStop = control_.stopAt != StopAt::noWriteNow;
    if (control_.stopAt != StopAt::endTime) stopReason = "stopAt in system/controlDict";

    while (!stopReason && time_ < control_.endTime - 1e-9 * std::max(control_.endTime - startTime, 1e-300)) {
        if (control_.adjustTimeStep) {
            const TimeStepChoice choice = chooseTimeStep(stepInputs_, maxFluidSpeed(), rates_.maxAcceleration);
            deltaT_ = choice.deltaT;
            criterion_ = choice.criterion;
        }
        const double dt = schedule->limit(time_, deltaT_);
        const double timeBefore = time_;
        const long long stepBefore = step_;
        try {
            advance(dt);
        } catch (const RunError&) {
            writeLastGoodState(timeBefore, stepBefore, log);
            throw;
        }
        // Land exactly on the end and write times the step was shortened to reach.
        if (std::fabs(time_ - control_.endTime) <= 1e-9 * dt) time_ = control_.endTime;
        const double nextWrite = schedule->nextWriteTime();
        if (std::fabs(time_ - nextWrite) <= 1e-9 * control_.writeInterval) time_ = nextWrite;
        for (auto& f : functions_) f->execute(particles_, time_, step_);

        const double clock = secondsSince(wallStart);
        const bool writeNow = schedule->due(time_, step_, clock);
        if (writeNow || clock - lastReport >= 1.0) {
            lastReport = clock;
            const double done = (time_ - startTime) / (control_.endTime - startTime);
            const double left = done > 0.0 ? clock * (1.0 - done) / done : 0.0;
            fmt::print(log, "Time = {:.6g}  step {}  deltaT = {:.3e} ({})  {:.1f}%  about {:.0f} s left\n", time_,
                       step_, dt, criterion_, 100.0 * done, left);
            fmt::print(log, "    ExecutionTime = {:.2f} s  ClockTime = {:.0f} s\n", clock, clock);
        }
        if (writeNow) write(log);
        if (StopSignals::requested()) stopReason = StopSignals::signal() == SIGINT ? "SIGINT" : "SIGTERM";
        if (control_.runTimeModifiable) {
            if (auto changed = watcher.poll(clock, log)) {
                control_ = *changed;
                schedule.emplace(control_, time_, clock);
                stepInputs_.maxCo = control_.maxCo;
                stepInputs_.maxDeltaT = control_.maxDeltaT;
                if (control_.stopAt != StopAt::endTime) {
                    stopReason = "stopAt in system/controlDict";
                    writeAtStop = control_.stopAt == StopAt::writeNow;
                }
            }
        }
        log.flush();
    }
    if (writeAtStop && lastWrittenTime_ != time_ && (time_ > startTime || control_.stopAt == StopAt::writeNow))
        write(log);

    for (auto& f : functions_) f->finish();
    RunSummary summary{time_, step_ - firstStep, writes_, secondsSince(wallStart), phases_};
    if (stopReason) fmt::print(log, "\nStopped at time {:.9g} on {} (the last state is written)\n", time_, stopReason);
    fmt::print(log, "\nExecutionTime = {:.2f} s  ClockTime = {:.0f} s\n", summary.wallSeconds, summary.wallSeconds);
    fmt::print(log, "{} steps, {:.3g} particle-steps/s\n\nEnd\n", summary.steps,
               static_cast<double>(summary.steps) * static_cast<double>(particles_.size()) /
                   std::max(summary.wallSeconds, 1e-9));
    return summary;
}

template <int Dim> RunSummary Simulation<Dim>::runSteps(long long steps)
{
    const auto wallStart = Clock::now();
    phases_ = {};
    evaluateRates(rates_);
    for (long long k = 0; k < steps; ++k) {
        if (control_.adjustTimeStep)
            deltaT_ = chooseTimeStep(stepInputs_, maxFluidSpeed(), rates_.maxAcceleration).deltaT;
        advance(deltaT_);
    }
    return {time_, steps, 0, secondsSince(wallStart), phases_};
}

template <int Dim> void Simulation<Dim>::writeTime(std::ostream& log)
{
    if (!writer_) writer_.emplace(setup_.caseDir, setup_.caseName);
    write(log);
}

template class Simulation<2>;
template class Simulation<3>;

} // namespace marea
