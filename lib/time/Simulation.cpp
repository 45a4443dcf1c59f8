#include "time/Simulation.hpp"

#include "formats/TimeName.hpp"
#include "particles/ParticleSetIO.hpp"
#include "sph/FluidRates.hpp"
#include "sph/density/SummationDensity.hpp"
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

// Wall particles hold a fixed temperature when their region has one in 0/T; else adiabatic.
template <int Dim>
std::vector<std::uint8_t> conductingWalls(const ParticleSet<Dim>& p, const std::optional<FieldSpec>& T)
{
    std::vector<std::uint8_t> conducts(p.size(), 0);
    if (!T) return conducts;
    for (std::size_t i = p.walls().begin; i < p.walls().end; ++i) {
        const auto it = T->regions.find(p.regions[static_cast<std::size_t>(p.region[i])].name);
        conducts[i] = it != T->regions.end() && it->second.kind != FieldValue::Kind::adiabatic;
    }
    return conducts;
}

template <int Dim>
std::array<bool, Dim> periodicAxes(const DomainBounds& domain)
{
    std::array<bool, Dim> out{};
    for (int d = 0; d < Dim; ++d)
        out[static_cast<std::size_t>(d)] =
            static_cast<std::size_t>(d) < domain.periodic.size() && domain.periodic[static_cast<std::size_t>(d)];
    return out;
}

// The grid of the neighbour search: the domain in cells of half the kernel's support.
template <int Dim>
CellList<Dim> cellListOf(const DomainBounds& domain, double radius)
{
    return CellList<Dim>(vectorOf<Dim>(domain.min), vectorOf<Dim>(domain.max), radius, periodicAxes<Dim>(domain), 2);
}

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start)
{
    return std::chrono::duration<double>(Clock::now() - start).count();
}

} // namespace

// What a state keeps lives in these, the particle set's own fields first.
template <int Dim>
auto Simulation<Dim>::stateFields()
{
    return [this](auto&& f) {
        forEachField(particles_, f);
        forEachField(rates_, f);
        forEachField(walls_, f);
        std::visit([&](auto& integrator) { integrator.forEachHistoryField(f); }, integrator_);
    };
}

template <int Dim>
auto Simulation<Dim>::ghostFields()
{
    return [this](auto&& f) {
        const auto refreshed = [&](const ParticleFieldInfo& info, auto& field) {
            if (info.refreshed) f(field);
        };
        forEachFieldWithInfo(particles_, refreshed);
        forEachFieldWithInfo(walls_, refreshed);
    };
}

template <int Dim>
Simulation<Dim>::Simulation(const CaseSetup& setup, ParticleSet<Dim> particles, const DomainBounds& domain,
                            double startTime, long long startStep, bool freshStart)
    : setup_(setup), particles_(std::move(particles)), bounds_(vectorOf<Dim>(domain.min), vectorOf<Dim>(domain.max)),
      formulation_(makeFormulation<Dim>(setup, particles_.dx, particles_.h, particles_.regions)),
      integratorChoice_(readIntegratorChoice(setup.schemes.dict)),
      domain_(setup.decomposition, formulation_.kernelRadius(), particles_.h, bounds_.min(), bounds_.max()),
      cells_(cellListOf<Dim>(domain, formulation_.kernelRadius())), integrator_(integratorChoice_.make<Dim>()),
      reorderEvery_(setup.control.reorderEvery), dropLeaving_(setup.control.dropLeavingParticles),
      damping_(setup.damping), time_(startTime), step_(startStep), deltaT_(setup.control.deltaT)
{
    // A model's own per-particle fields (particles/ModelFields.hpp) are added before this point,
    // while the particles are still in the order of the file; what a restart kept that no model
    // takes up goes.
    particles_.modelFields.dropUnclaimed();
    domain_.distribute(particles_, cells_);
    if (formulation_.terms.transportVelocity()) {
        // v~ - v comes from a restart's state.h5; a fresh start (or a state written without
        // the transport velocity) starts from v~ = v.
        particles_.transportCorrection.resize(particles_.size(), Vector<Dim>::Zero());
    } else {
        particles_.transportCorrection.clear();
    }
    // An integrator that steps the velocity from further back than the last state never sees a
    // damping applied after each step: the zones would act only on its correction steps.
    const bool stepsFromLastState = std::visit([](const auto& i) { return i.stepsFromLastState; }, integrator_);
    if (!setup.damping.empty() && !stepsFromLastState)
        throw InputError("constant/dampingZones", setup.damping.front().line, setup.damping.front().name,
                         fmt::format("damping zones need an integrator that steps from the last state, and {} "
                                     "steps the velocity from two steps back",
                                     integratorChoice_.describe()),
                         "use 'integrator: { type: symplectic }' (or predictorCorrector) in system/sphSchemes");
    if (setup.motion) {
        // The walls stand where the motion has them at the start time: they take its velocity.
        wallMotion_.emplace(*setup.motion, particles_.regions);
        wallTime_ = startTime;
        moveWallsTo(startTime);
    }
    stepInputs_ = timeStepInputsOf(setup, particles_.h, formulation_.models);
    rates_.resize(particles_.size());
    // Only what the pair terms read (25 bytes a particle otherwise unused).
    if (formulation_.terms.mirroredWallVelocity) walls_.viscousVelocity = particles_.velocity;
    if (formulation_.terms.conduction() && !particles_.temperature.empty()) {
        walls_.conducts = conductingWalls(particles_, setup.T);
        walls_.conductionTemperature = particles_.temperature; // the walls' own; mirrored each evaluation if chosen
    }
    domain_.chooseGhosts(particles_, cells_, stateFields(), time_);
    updatePressure();
    // The walls' passes search a list of the fluid alone in 3D, where they are surfaces around a
    // volume of water: most of their candidates are walls, and most walls have no fluid near. In
    // 2D they are lines, few next to an area of fluid, and the second list saves less than it
    // costs, with its cell starts 4 B for each of a grid of more cells than particles
    // (docs/performance.md, "The walls' cell list of the fluid alone").
    const bool fluidCellsPay = Dim == 3;
    if (fluidCellsPay &&
        ((freshStart && formulation_.models.fluidCellsAtStart()) || formulation_.models.fluidCellsEveryEvaluation()))
        fluidCells_.emplace(cellListOf<Dim>(domain, formulation_.kernelRadius()));
    if (freshStart) {
        // The wall model's start (the virtual walls' hydrostatic density).
        buildCells();
        std::visit(
            [&](const auto& walls, const auto& kernel, const auto& eos) {
                walls.initialise(particles_, fluidCells(), kernel, eos, formulation_.terms.template gravity<Dim>());
            },
            formulation_.models.walls, formulation_.kernel, formulation_.eos);
        domain_.forward(particles_.density);
        updatePressure();
    }
    if (!formulation_.models.fluidCellsEveryEvaluation()) fluidCells_.reset(); // the start's only
}

template <int Dim>
void Simulation<Dim>::resumeIntegrator(const StateFileData& state)
{
    std::visit(
        [&](auto& integrator) {
            if constexpr (requires { integrator.resume(state, particles_.id); })
                integrator.resume(state, particles_.id);
        },
        integrator_);
}

template <int Dim>
TimeStepChoice Simulation<Dim>::timeStep(const ControlSettings& control)
{
    TimeStepInputs inputs = stepInputs_;
    inputs.maxCo = control.maxCo;
    inputs.maxDeltaT = control.maxDeltaT;
    const TimeStepChoice limit = chooseTimeStep(inputs, maxFluidSpeed(), communicator().max(rates_.maxAcceleration));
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

template <int Dim>
void Simulation<Dim>::updatePressure()
{
    std::visit(
        [&](const auto& e) {
            auto& p = particles_;
            parallelFor(p.all(), [&](std::size_t i) { p.pressure[i] = e.pressure(p.density[i]); });
        },
        formulation_.eos);
}

// A particle outside the grid would leave the cell list incomplete: never go on with one.
template <int Dim>
void Simulation<Dim>::buildCells()
{
    const std::optional<std::size_t> outside = domain_.buildCells(cells_, particles_);
    if (!communicator().any(outside.has_value())) {
        if (fluidCells_) fluidCells_->selectFirst(cells_, particles_.fluidCount); // the fluid of each cell
        return;
    }
    checkParticles(); // names the fluid particle that left
    std::optional<std::string> message;
    if (outside) {
        const std::size_t i = *outside;
        message = fmt::format("wall particle {} at ({}) lies outside the domain of constant/particles.h5\n"
                              "    hint: widen 'domain' in system/particleDict and run genParticles again",
                              particles_.id[i],
                              fmt::join(particles_.position[i].data(), particles_.position[i].data() + Dim, " "));
    }
    failEverywhere(message);
}

// The same RunError on every process, so that all of them write the last good state and stop with
// one status: the message of the lowest process that has one.
template <int Dim>
void Simulation<Dim>::failEverywhere(const std::optional<std::string>& localMessage) const
{
    throw RunError(domain_.agreedError(localMessage).value_or(localMessage.value_or("")));
}

template <int Dim>
void Simulation<Dim>::failIfAny(const std::optional<std::string>& localMessage) const
{
    if (const std::optional<std::string> message = domain_.agreedError(localMessage)) throw RunError(*message);
}

// A fixed step above the limits is the likeliest cause of a failure, whatever the symptom.
template <int Dim>
std::optional<std::string> Simulation<Dim>::fixedStepHint() const
{
    if (!fixedOver_) return std::nullopt;
    return fmt::format("deltaT {:.6g} s in system/controlDict is {:.3g} times the {} limit {:.6g} s "
                       "(adjustTimeStep no): lower deltaT, or set adjustTimeStep yes",
                       fixedDeltaT_, fixedDeltaT_ / fixedOver_->deltaT, fixedOver_->criterion, fixedOver_->deltaT);
}

template <int Dim>
void Simulation<Dim>::checkParticles() const
{
    const std::size_t first = bounds_.firstBad(particles_);
    std::optional<std::string> message;
    if (first < particles_.fluid().end) message = bounds_.describeBad(particles_, first, time_, fixedStepHint());
    failIfAny(message);
}

// The fluid back into the domain along the periodic axes.
template <int Dim>
void Simulation<Dim>::wrapFluid()
{
    if (cells_.hasPeriodicAxes())
        parallelFor(particles_.fluid(), [&](std::size_t i) { cells_.wrap(particles_.position[i]); });
}

template <int Dim>
void Simulation<Dim>::evaluateRates(RateFields<Dim>& rates)
{
    {
        const PhaseTimer timer(phases_.neighbourSearch);
        wrapFluid();
        domain_.refreshGhosts(particles_, cells_, ghostFields());
        buildCells();
    }
    const PhaseTimer timer(phases_.pairLoops);
    const Formulation<Dim>& f = formulation_;
    if (f.models.summationDensity) {
        std::visit([&](const auto& kernel) { sumDensity(particles_, cells_, kernel, f.wallsInSums()); }, f.kernel);
        domain_.forward(particles_.density);
    }
    updatePressure();
    // The state of the walls and of the energy model before the pair loop (the generalised
    // wall's extrapolation, the mirrored wall temperature).
    std::visit(
        [&](const auto& walls, const auto& kernel, const auto& eos) {
            walls.beforeRates(particles_, fluidCells(), kernel, eos, f.terms.template gravity<Dim>(),
                              f.terms.wallPressureFloor(), walls_);
        },
        f.models.walls, f.kernel, f.eos);
    std::visit(
        [&](const auto& energy, const auto& kernel) { energy.beforeRates(particles_, fluidCells(), kernel, walls_); },
        f.models.energy, f.kernel);
    // What the wall and energy models set on the owned walls, on their ghosts too.
    domain_.forward(particles_.density);
    domain_.forward(particles_.pressure);
    domain_.forward(walls_.viscousVelocity);
    domain_.forward(walls_.conductionTemperature);
    // The viscosity's pass before the loop (the SPS stresses of this state).
    std::visit(
        [&](const auto& viscosity, const auto& kernel) {
            viscosity.beforePairLoop(particles_, cells_, kernel, walls_, f.wallsInSums());
        },
        f.models.viscosity, f.kernel);
    domain_.forward(walls_.spsStress);
    std::visit(
        [&](const auto& kernel) { computeRates(particles_, cells_, fluidCells(), kernel, f.terms, walls_, rates); },
        f.kernel);
    pairCount_.pairs += rates.fluidPairs;
    pairCount_.fluidVisits += particles_.fluid().size();
}

template <int Dim>
void Simulation<Dim>::moveWallsTo(double t)
{
    if (!wallMotion_) return;
    wallMotion_->move(particles_, wallTime_, t, walls_.acceleration);
    wallTime_ = t;
}

template <int Dim>
double Simulation<Dim>::maxFluidSpeed() const
{
    // A maximum is exact, so the thread count does not change it; with a domain decomposition
    // it is the global one (parallel/Communicator).
    const double speed2 =
        parallelMax(particles_.fluid(), [&](std::size_t i) { return particles_.velocity[i].squaredNorm(); });
    return std::sqrt(communicator().max(speed2));
}

// The master writes the serial layout (fluid by id, then walls by id); with several processes,
// each particle's process as the field 'processor'. All processes then share one outcome.
template <int Dim>
void Simulation<Dim>::writeState(TimeDirectoryWriter& writer, const std::string& timeName, const StateRecord& record)
{
    const PhaseTimer timer(phases_.output);
    StateFileView history;
    std::visit([&](const auto& integrator) { integrator.record(history); }, integrator_);
    const GatheredState<Dim> all = domain_.gatherState(particles_, history);
    domain_.onMaster([&] {
        StateSnapshot<Dim> state(all.particles, time_, deltaT_, step_);
        StateFileView& view = state.view();
        view.writeIndex = record.writeIndex;
        view.particlesFingerprint = record.particlesFingerprint;
        view.integratorSteps = all.history.integratorSteps;
        view.fields.insert(view.fields.end(), all.history.fields.begin(), all.history.fields.end());
        VtpView fluid = vtpOf(all.particles, true), walls = vtpOf(all.particles, false);
        if (!all.owner.empty()) {
            fluid.integerFields.push_back({"processor", all.owner.subspan(0, all.particles.fluidCount)});
            walls.integerFields.push_back({"processor", all.owner.subspan(all.particles.fluidCount)});
        }
        writer.write(time_, timeName, {fluid, walls, view});
    });
}

// Between steps, from the cell list of the last evaluation (same positions): particles,
// their rates and the integrator's history move together.
template <int Dim>
void Simulation<Dim>::reorderParticles()
{
    const PhaseTimer timer(phases_.neighbourSearch);
    reordering_.compute(cells_, particles_.fluid().end, particles_.size()); // the owned fluid
    reordering_.apply(particles_);
    forEachField(rates_, [&](auto& field) { reordering_.permute(field); });
    std::visit([&](auto& integrator) { integrator.permute(reordering_); }, integrator_);
}

template <int Dim>
void Simulation<Dim>::advance(double dt)
{
    // With a domain decomposition the reordering waits for the next redistribution, which it
    // would otherwise force (the halo's indices): it changes only the speed, never a result.
    const bool reorderDue = reorderEvery_ > 0 && step_ - lastReorder_ >= reorderEvery_;
    const bool redistribute = domain_.redistributionDue(step_);
    if (reorderDue && (redistribute || !domain_.reordersOnlyWhenRedistributing())) {
        reorderParticles();
        lastReorder_ = step_;
    }
    if (redistribute) {
        domain_.redistribute(particles_, cells_, stateFields(), step_, time_);
        // A density filter after a step without an evaluation of its own (Verlet's) searches the
        // cell list of the last evaluation, of these positions, whose indices the migration
        // changed: built again here, it is the list a serial run searches.
        buildCells();
    }
    deltaT_ = dt;
    std::visit(
        [&](auto& integrator) {
            integrator.step(particles_, dt, setup_.physics.rho0, rates_, [&](RateFields<Dim>& r, double sinceStart) {
                moveWallsTo(time_ + sinceStart);
                evaluateRates(r);
            });
        },
        integrator_);
    ++step_;
    time_ += dt;
    moveWallsTo(time_);
    if (!damping_.empty()) damping_.apply(particles_, dt);
    std::visit(
        [&](const auto& filter, const auto& kernel) {
            if (filter.every > 0 && step_ % filter.every == 0) {
                domain_.refreshGhosts(particles_, cells_, ghostFields());
                const PhaseTimer timer(phases_.pairLoops);
                filter.apply(particles_, cells_, kernel, formulation_.wallsInSums(), scratch_);
            }
        },
        formulation_.models.filter, formulation_.kernel);
    shiftParticles(dt);
    dropLeavingParticles();
    failIfAny(domain_.checkDisplacement(particles_, cells_, fixedStepHint()));
    evaluateRates(rates_);
    checkParticles();
}

// Particle shifting moves the particles of the finished step, found from a cell list of their
// new positions (the step's last one is of its middle).
template <int Dim>
void Simulation<Dim>::shiftParticles(double dt)
{
    std::visit(
        [&](const auto& shifting, const auto& kernel) {
            if (!shifting.on()) return;
            {
                const PhaseTimer timer(phases_.neighbourSearch);
                wrapFluid();
                domain_.refreshGhosts(particles_, cells_, ghostFields());
                buildCells();
            }
            const PhaseTimer timer(phases_.pairLoops);
            shifting.apply(particles_, cells_, kernel, dt, formulation_.wallsInSums(), shifts_);
        },
        formulation_.models.shifting, formulation_.kernel);
}

// With particlesLeavingDomain: drop, the fluid particles outside the domain at the end of a step
// leave the arrays (every per-particle field and the integrator's history with them), before the
// cell list, which has no place for them, is built. A particle with a value that is not finite
// is not dropped: checkParticles stops the run on it, as it would without the option. With a
// domain decomposition each process drops its own, and where any did, all choose the ghosts
// again (a copy of a dropped particle must not stay).
template <int Dim>
void Simulation<Dim>::dropLeavingParticles()
{
    droppedLastStep_ = 0;
    if (!dropLeaving_) return;
    const auto& p = particles_;
    const std::size_t count = bounds_.markLeaving(p, leaving_);
    const std::size_t everywhere = communicator().sum(count);
    if (everywhere == 0) return;
    domain_.remove(
        particles_, cells_, stateFields(),
        [&] {
            removal_.compute(leaving_, p.fluidCount, p.size());
            removal_.apply(particles_);
            forEachField(walls_, [&](auto& field) { removal_.apply(field); });
            forEachField(rates_, [&](auto& field) { removal_.apply(field); });
            std::visit([&](auto& integrator) { integrator.remove(removal_); }, integrator_);
            rates_.resize(particles_.size()); // evaluated again before the next step
        },
        time_);
    droppedLastStep_ = everywhere;
    droppedTotal_ += everywhere;
    fluidLeft_ = communicator().sum(particles_.fluid().size());
}

// A step that failed leaves the particles as they were before it, for writing the last good
// state, so the user can look at what went wrong and restart from just before it.
template <int Dim>
void Simulation<Dim>::restoreStepStart(double time, long long step)
{
    moveWallsTo(time); // turns a rotating wall's normals back; the positions come back exactly below
    std::visit([&](const auto& integrator) { integrator.restoreStart(particles_); }, integrator_);
    time_ = time;
    step_ = step;
    updatePressure();
}

template <int Dim>
RunSummary Simulation<Dim>::runSteps(long long steps)
{
    const auto wallStart = Clock::now();
    phases_ = {};
    evaluateRates(rates_);
    for (long long k = 0; k < steps; ++k) advance(timeStep(setup_.control).deltaT);
    return {time_, steps, 0, secondsSince(wallStart), phases_};
}

template <int Dim>
void Simulation<Dim>::writeTime(std::ostream& log)
{
    if (!writer_) writer_.emplace(setup_.caseDir, setup_.caseName);
    const std::string name = timeName(time_, setup_.control.timePrecision);
    writeState(*writer_, name, {});
    fmt::print(log, "    Writing time {}\n", name);
}

template <int Dim>
const ParticleSet<Dim>& Simulation<Dim>::allParticles()
{
    return domain_.gather(particles_);
}

template class Simulation<2>;
template class Simulation<3>;

} // namespace marea
