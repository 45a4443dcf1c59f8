#include "time/Simulation.hpp"

#include "formats/TimeName.hpp"
#include "particles/ParticleSetIO.hpp"
#include "sph/FluidRates.hpp"
#include "sph/GeneralisedWall.hpp"
#include "sph/MirroredWallTemperature.hpp"
#include "sph/MlsFilter.hpp"
#include "sph/ShepardFilter.hpp"
#include "sph/SummationDensity.hpp"
#include "time/RunError.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>
#include <omp.h>

#include <chrono>
#include <cmath>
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
      integrator_(makeIntegrator<Dim>(setup.schemes)), reorderEvery_(setup.control.reorderEvery), time_(startTime),
      step_(startStep), deltaT_(setup.control.deltaT)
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
    stepInputs_ = timeStepInputsOf(setup, h);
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
}

template <int Dim> void Simulation<Dim>::resumeIntegrator(const StateFileData& state)
{
    auto* verlet = std::get_if<Verlet<Dim>>(&integrator_);
    if (verlet == nullptr || state.previousVelocity.size() != particles_.size() * Dim) return;
    StepState<Dim> previous;
    previous.velocity.resize(particles_.size());
    for (std::size_t i = 0; i < particles_.size(); ++i)
        for (int d = 0; d < Dim; ++d)
            previous.velocity[i][d] = state.previousVelocity[i * Dim + static_cast<std::size_t>(d)];
    previous.density = state.previousDensity;
    previous.temperature = state.previousTemperature;
    verlet->resume(std::move(previous), state.integratorSteps);
}

template <int Dim> TimeStepChoice Simulation<Dim>::timeStep(const ControlSettings& control)
{
    TimeStepInputs inputs = stepInputs_;
    inputs.maxCo = control.maxCo;
    inputs.maxDeltaT = control.maxDeltaT;
    const TimeStepChoice limit = chooseTimeStep(inputs, maxFluidSpeed(), rates_.maxAcceleration);
    if (control.adjustTimeStep) {
        fixedOver_.reset();
        return limit;
    }
    fixedDeltaT_ = control.deltaT;
    if (control.deltaT > limit.deltaT)
        fixedOver_ = limit;
    else
        fixedOver_.reset();
    return {control.deltaT, "deltaT"};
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
        // A fixed step above the limits is the likeliest cause, whatever the symptom.
        const std::string hint =
            fixedOver_ ? fmt::format("deltaT {:.6g} s in system/controlDict is {:.3g} times the {} limit {:.6g} s "
                                     "(adjustTimeStep no): lower deltaT, or set adjustTimeStep yes",
                                     fixedDeltaT_, fixedDeltaT_ / fixedOver_->deltaT, fixedOver_->criterion,
                                     fixedOver_->deltaT)
            : isFinite ? "check the walls enclose the fluid, or widen 'domain' in system/particleDict"
                       : "the run became unstable: lower maxCo in system/controlDict, or add artificial viscosity";
        throw RunError(fmt::format("particle {} {} at time {:.6g}: position ({}), velocity ({}), density {:.6g}\n"
                                   "    hint: {}",
                                   p.id[i], isFinite ? "left the domain" : "has a value that is not finite", time_, x,
                                   v, p.density[i], hint));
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

template <int Dim>
void Simulation<Dim>::writeState(TimeDirectoryWriter& writer, const std::string& timeName, const StateRecord& record)
{
    const PhaseTimer timer(phases_.output);
    StateSnapshot<Dim> state(particles_, time_, deltaT_, step_);
    StateFileView& view = state.view();
    view.writeIndex = record.writeIndex;
    view.particlesFingerprint = record.particlesFingerprint;
    std::visit([&](const auto& integrator) { integrator.record(view); }, integrator_);
    const TimeDirectoryContent content{vtpOf(particles_, true), vtpOf(particles_, false), view};
    writer.write(time_, timeName, content);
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
    if (reorderEvery_ > 0 && step_ % reorderEvery_ == 0) reorderParticles();
    deltaT_ = dt;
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

// A step that failed leaves the particles as they were before it, for writing the last good
// state, so the user can look at what went wrong and restart from just before it.
template <int Dim> void Simulation<Dim>::restoreStepStart(double time, long long step)
{
    std::visit([&](const auto& integrator) { integrator.restoreStart(particles_); }, integrator_);
    time_ = time;
    step_ = step;
    updatePressure();
}

template <int Dim> RunSummary Simulation<Dim>::runSteps(long long steps)
{
    const auto wallStart = Clock::now();
    phases_ = {};
    evaluateRates(rates_);
    for (long long k = 0; k < steps; ++k) advance(timeStep(setup_.control).deltaT);
    return {time_, steps, 0, secondsSince(wallStart), phases_};
}

template <int Dim> void Simulation<Dim>::writeTime(std::ostream& log)
{
    if (!writer_) writer_.emplace(setup_.caseDir, setup_.caseName);
    const std::string name = timeName(time_, setup_.control.timePrecision);
    writeState(*writer_, name, {});
    fmt::print(log, "    Writing time {}\n", name);
}

template class Simulation<2>;
template class Simulation<3>;

} // namespace marea
