#include "time/RunTime.hpp"

#include "core/ProcessCpuTime.hpp"
#include "formats/TimeName.hpp"
#include "formulation/EquationOfStateChoice.hpp"
#include "functionObjects/FunctionObjects.hpp"
#include "particles/ParticleSetIO.hpp"
#include "time/RunError.hpp"
#include "time/RunHeader.hpp"
#include "time/WallViscousVelocityOf.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <ostream>

namespace marea {

namespace {

std::vector<Override> controlOverrides(const CaseSetup& setup)
{
    const auto it = setup.overrides.find("system/controlDict");
    return it == setup.overrides.end() ? std::vector<Override>{} : it->second;
}

} // namespace

template <int Dim>
RunTime<Dim>::RunTime(const CaseSetup& setup, Simulation<Dim>& simulation, const RunStart& start, std::ostream& log)
    : setup_(setup), simulation_(simulation), log_(log), start_(start), control_(setup.control),
      writer_(setup.caseDir, setup.caseName), watcher_(setup.caseDir, controlOverrides(setup)),
      wallStart_(std::chrono::steady_clock::now()), startTime_(simulation.time()), firstStep_(simulation.step())
{
    // Validated (and their files opened) only once everything else is known to be good.
    // With a domain decomposition the master alone writes their files (from every process's
    // particles); the others only validate them.
    const Formulation<Dim>& solverFormulation = simulation.formulation();
    const FunctionObjectCase on{simulation.particles().regions,
                                solverFormulation.models.kernel,
                                setup.gravity,
                                restPressureOf(solverFormulation.eos),
                                setup.physics.rho0,
                                setup.physics.nu,
                                wallViscousVelocityOf(solverFormulation.models.walls)};
    // The output of a restart goes to a folder named as the time directory it starts from.
    const std::string startName = timeName(startTime_, control_.timePrecision);
    functions_ = master() ? makeFunctionObjects<Dim>(setup.control.functions, setup.caseDir, startName, on)
                          : buildFunctionObjects<Dim>(setup.control.functions, on);
    auto formulation = simulation_.formulation().describe();
    formulation.emplace_back("Integrator", simulation_.integrator().describe());
    if (start.followFreeCores) threads_.emplace(omp_get_max_threads());
    printRunHeader(log_, setup_, simulation_.allParticles(), start_.commandLine, formulation,
                   threads_ && threads_->following());
    if (const std::string processes = simulation_.describeDecomposition(); !processes.empty())
        fmt::print(log_, "{}\n", processes);
    if (control_.dropLeavingParticles) {
        fmt::print(log_, "Leaving     : fluid particles that leave the domain are dropped and counted "
                         "(particlesLeavingDomain drop), in postProcessing/droppedParticles\n\n");
    }
    if (control_.dropLeavingParticles && master()) {
        dropped_ = DatFile(setup.caseDir / "postProcessing" / "droppedParticles" / startName / "droppedParticles.dat");
        dropped_.writeLine("# fluid particles dropped from the run when they left the domain");
        dropped_.writeLine("# time step dropped total fluidLeft");
    }
    schedule_.emplace(control_, startTime_, 0.0, start_.writeIndex);
    writeAtStop_ = control_.stopAt != StopAt::noWriteNow;
    if (control_.stopAt != StopAt::endTime) stopReason_ = "stopAt in system/controlDict";
}

template <int Dim>
double RunTime<Dim>::clockSeconds() const
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart_).count();
}

template <int Dim>
void RunTime<Dim>::start()
{
    started_ = true;
    simulation_.evaluateStartRates();
    if (start_.fresh) {
        // ParaView shows the start as time 0, from files kept apart from the inputs of 0/.
        const auto& p = simulation_.allParticles();
        if (master()) writer_.writeInitial(vtpOf(p, true), vtpOf(p, false));
    }
    executeFunctions();
    warnFixedStep();
    startSeconds_ = clockSeconds();
    startPhases_ = simulation_.phases();
    startCallSeconds_ = Communicator::secondsInCalls();
    fmt::print(log_, "Starting time loop\n\n");
}

// A fixed step above the limits is how a run blows up without a word: say so at the start.
template <int Dim>
void RunTime<Dim>::warnFixedStep()
{
    if (control_.adjustTimeStep) return;
    ControlSettings adjusted = control_;
    adjusted.adjustTimeStep = true;
    const TimeStepChoice limit = simulation_.timeStep(adjusted);
    if (control_.deltaT > limit.deltaT)
        fmt::print(log_,
                   "Warning: deltaT {:.6g} s (system/controlDict, adjustTimeStep no) is {:.3g} times the {} limit "
                   "{:.6g} s at the start: the run may become unstable; lower deltaT or set adjustTimeStep yes\n\n",
                   control_.deltaT, control_.deltaT / limit.deltaT, limit.criterion, limit.deltaT);
}

template <int Dim>
bool RunTime<Dim>::loop()
{
    if (!started_) start();
    if (!stopReason_.empty()) return false;
    const double t = simulation_.time();
    const double stop = schedule_->stopTime();
    return t < stop - 1e-9 * std::max(stop - startTime_, 1e-300);
}

template <int Dim>
void RunTime<Dim>::step()
{
    const TimeStepChoice choice = simulation_.timeStep(control_);
    criterion_ = choice.criterion;
    const double dt = schedule_->limit(simulation_.time(), choice.deltaT);
    const double timeBefore = simulation_.time();
    const long long stepBefore = simulation_.step();
    try {
        simulation_.advance(dt);
    } catch (const RunError&) {
        // The state before the failed step, for looking at what went wrong and restarting.
        simulation_.restoreStepStart(timeBefore, stepBefore);
        fmt::print(log_, "\n    the step from time {:.9g} failed: writing the state before it\n", timeBefore);
        write();
        throw;
    }
    if (simulation_.droppedLastStep() > 0) reportDropped();
    // Land exactly on the end and write times the step was shortened to reach.
    const double stop = schedule_->stopTime();
    if (std::fabs(simulation_.time() - stop) <= 1e-9 * dt) simulation_.landOn(stop);
    const double nextWrite = schedule_->nextWriteTime();
    if (std::fabs(simulation_.time() - nextWrite) <= 1e-9 * control_.writeInterval) simulation_.landOn(nextWrite);
    const double functionsStart = clockSeconds();
    executeFunctions();
    const double clock = clockSeconds();
    functionSeconds_ += clock - functionsStart;
    followFreeCores(clock);
    const Communicator& processes = simulation_.communicator();
    stopOnRequestOfFunctions();
    // Decided alike on every process (a clockTime write, a signal, a changed controlDict).
    const bool writeNow = processes.any(schedule_->due(simulation_.time(), simulation_.step(), clock));
    if (writeNow || clock - lastReport_ >= 1.0) {
        lastReport_ = clock;
        report(dt);
    }
    if (writeNow) write();
    if (processes.any(StopSignals::requested())) {
        const int number = StopSignals::signal();
        stopReason_ = number == SIGINT ? "SIGINT" : number == SIGUSR1 ? "SIGUSR1" : "SIGTERM";
    }
    if (control_.runTimeModifiable) {
        std::optional<ControlSettings> changed;
        if (master()) changed = watcher_.poll(clock, log_);
        if (processes.any(changed.has_value())) {
            // The others read the file the master read; one that finds it broken (an editor still
            // writing it) keeps every process on the settings it had, rather than some on each.
            bool broken = false;
            if (!changed) {
                try {
                    changed = readControlDict(setup_.caseDir, controlOverrides(setup_));
                } catch (const InputError&) {
                    broken = true;
                }
            }
            if (processes.any(broken)) {
                changed.reset();
                fmt::print(log_, "    system/controlDict changed again while being read; the run goes on with the "
                                 "settings it had until the next change\n");
            }
        }
        if (changed) {
            control_ = *changed;
            schedule_.emplace(control_, simulation_.time(), clock);
            simulation_.setReorderEvery(control_.reorderEvery);
            simulation_.setDropLeavingParticles(control_.dropLeavingParticles);
            if (control_.stopAt != StopAt::endTime) {
                stopReason_ = "stopAt in system/controlDict";
                writeAtStop_ = control_.stopAt == StopAt::writeNow;
            }
        }
    }
    log_.flush();
}

template <int Dim>
void RunTime<Dim>::report(double dt)
{
    const double clock = clockSeconds();
    const double t = simulation_.time();
    const double done = (t - startTime_) / (schedule_->stopTime() - startTime_);
    const double left = done > 0.0 ? clock * (1.0 - done) / done : 0.0;
    fmt::print(log_, "Time = {:.6g}  step {}  deltaT = {:.3e} ({})  {:.1f}%  about {:.0f} s left\n", t,
               simulation_.step(), dt, criterion_, 100.0 * done, left);
    fmt::print(log_, "    ExecutionTime = {:.2f} s  ClockTime = {:.0f} s\n", processCpuSeconds(), clock);
}

template <int Dim>
void RunTime<Dim>::reportDropped()
{
    fmt::print(log_, "    Dropped {} fluid particle{} that left the domain at time {:.6g} ({} in all, {} fluid left)\n",
               simulation_.droppedLastStep(), simulation_.droppedLastStep() == 1 ? "" : "s", simulation_.time(),
               simulation_.droppedTotal(), simulation_.fluidLeft());
    if (dropped_.isOpen())
        dropped_.writeLine(fmt::format("{:.9g} {} {} {} {}", simulation_.time(), simulation_.step(),
                                       simulation_.droppedLastStep(), simulation_.droppedTotal(),
                                       simulation_.fluidLeft()));
}

template <int Dim>
void RunTime<Dim>::write()
{
    const double t = simulation_.time();
    const std::string name = timeName(t, control_.timePrecision);
    try {
        simulation_.writeState(writer_, name, {schedule_->index(), start_.particlesFingerprint});
    } catch (const std::runtime_error& e) {
        throw std::runtime_error(fmt::format(
            "{}\n    hint: the run stopped at time {:.9g}, after the last complete write; check that the case "
            "folder is writable, has room, and holds no file named like a time ({}); then restart with "
            "startFrom latestTime",
            e.what(), t, name));
    }
    ++writes_;
    lastWrittenTime_ = t;
    fmt::print(log_, "    Writing time {}\n", name);
    if (master()) purge();
}

template <int Dim>
void RunTime<Dim>::executeFunctions()
{
    if (functions_.empty()) return;
    const double t = simulation_.time();
    // Every particle on the master only when a function object due now needs them all: the
    // others combine what each process finds among its own, and a gather every step would
    // cost a parallel run more than its pair loops.
    const bool gather = std::any_of(functions_.begin(), functions_.end(),
                                    [&](const auto& f) { return f->needsAllParticles() && f->dueAt(t); });
    const ParticleSet<Dim>& own = simulation_.particles();
    const ParticleSet<Dim>& all = gather ? simulation_.allParticles() : own;
    const Communicator& processes = simulation_.communicator();
    for (auto& f : functions_) f->execute(f->needsAllParticles() ? all : own, t, simulation_.step(), processes);
}

// A function object that asks the run to end (steadyState) ends it at this step, on every
// process: the master's reason, which the others' equal (their values are combined alike).
template <int Dim>
void RunTime<Dim>::stopOnRequestOfFunctions()
{
    if (functions_.empty()) return; // the same list on every process: none skips the reduction alike
    std::optional<std::string> request;
    for (const auto& f : functions_)
        if (!request) request = f->stopRequest();
    if (simulation_.communicator().any(master() && request.has_value()) && stopReason_.empty())
        stopReason_ = request.value_or("a function object's request");
}

template <int Dim>
bool RunTime<Dim>::master() const
{
    return simulation_.communicator().isMaster();
}

// purgeWrite: only the newest N time directories stay (the initial state is not one).
template <int Dim>
void RunTime<Dim>::purge()
{
    const int keep = control_.purgeWrite;
    if (keep <= 0) return;
    for (;;) {
        std::vector<std::string> written;
        for (const auto& e : writer_.collection().entries())
            if (e.directory.empty()) written.push_back(e.timeName);
        if (static_cast<int>(written.size()) <= keep) return;
        writer_.remove(written.front());
    }
}

template <int Dim>
RunSummary RunTime<Dim>::end()
{
    if (!started_) start();
    const double t = simulation_.time();
    if (writeAtStop_ && lastWrittenTime_ != t && (t > startTime_ || control_.stopAt == StopAt::writeNow)) write();
    if (master())
        for (auto& f : functions_) f->finish();
    const double wall = clockSeconds();
    RunSummary summary{t, simulation_.step() - firstStep_, writes_, wall, simulation_.phases()};
    if (!stopReason_.empty())
        fmt::print(log_, "\nStopped at time {:.9g} on {} (the last state is written)\n", t, stopReason_);
    fmt::print(log_, "\nExecutionTime = {:.2f} s  ClockTime = {:.0f} s\n", processCpuSeconds(), wall);
    if (control_.dropLeavingParticles)
        fmt::print(log_, "Dropped {} fluid particles that left the domain\n", simulation_.droppedTotal());
    fmt::print(log_, "{}", simulation_.decompositionSummary(summary.steps));
    printTimeShares(summary);
    if (threads_ && threads_->stepsByThreads().size() > 1) {
        const auto& steps = threads_->stepsByThreads();
        std::vector<std::string> shares;
        for (auto it = steps.rbegin(); it != steps.rend(); ++it)
            shares.push_back(fmt::format("{} on {}", it->second, it->first));
        fmt::print(log_, "Steps by threads: {} (fewer while other processes held cores)\n", fmt::join(shares, ", "));
    }
    fmt::print(log_, "{}", simulation_.callSeconds(startCallSeconds_));
    const auto& p = simulation_.particles();
    const std::size_t ownedParticles = simulation_.communicator().sum(p.fluid().size() + p.walls().size());
    // The pairs of the whole run (its first rates included) over its clock time, like the
    // particle-steps: what a formulation costs per pair, comparable between cases.
    const PairCount& own = simulation_.pairCount();
    const Communicator& processes = simulation_.communicator();
    const double pairs = static_cast<double>(processes.sum(static_cast<std::size_t>(own.pairs)));
    const double visits = static_cast<double>(processes.sum(static_cast<std::size_t>(own.fluidVisits)));
    const double seconds = std::max(wall, 1e-9);
    fmt::print(log_,
               "{} steps, {:.3g} particle-steps/s, {:.3g} pairs/s ({:.1f} neighbours per fluid particle)\n\nEnd\n",
               summary.steps, static_cast<double>(summary.steps) * static_cast<double>(ownedParticles) / seconds,
               pairs / seconds, visits > 0.0 ? pairs / visits : 0.0);
    return summary;
}

// Between steps, the thread count the free cores allow (ThreadFollower), with a line in the log
// when it changes (the master's: each process follows the cores it sees).
template <int Dim>
void RunTime<Dim>::followFreeCores(double clock)
{
    if (!threads_) return;
    const auto change = threads_->update(clock);
    if (!change) return;
    fmt::print(log_, "Threads     : {} from time {:.6g} (step {}): other processes keep {:.2f} of the {} cores busy\n",
               change->threads, simulation_.time(), simulation_.step(), change->othersBusy, change->cores);
}

// Where the clock time of the run went: the set-up before the loop (reading the case, the first
// rates, the initial state), the steps by phase, the writes and the function objects.
template <int Dim>
void RunTime<Dim>::printTimeShares(const RunSummary& s) const
{
    const PhaseSeconds& p = s.phases;
    const double neighbours = p.neighbourSearch - startPhases_.neighbourSearch;
    const double pairs = p.pairLoops - startPhases_.pairLoops;
    const double writes = p.output - startPhases_.output;
    const double steps = s.wallSeconds - startSeconds_ - writes - functionSeconds_;
    fmt::print(log_,
               "ClockTime by part: start {:.2f} s (first rates, initial state), steps {:.2f} s (neighbour search "
               "{:.2f}, pair loops {:.2f}, the rest {:.2f}), writes {:.2f} s, function objects {:.2f} s\n",
               startSeconds_, steps, neighbours, pairs, steps - neighbours - pairs, writes, functionSeconds_);
}

template class RunTime<2>;
template class RunTime<3>;

} // namespace marea
