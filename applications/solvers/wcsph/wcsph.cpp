// wcsph: the weakly compressible SPH solver. Reads the case, starts from the particles of
// genParticles and the initial fields of 0/ (or from a written time), runs to endTime.
// Exit status: 0 done (or nothing to do: already at endTime), 1 bad input, 2 the run failed (unstable, particle lost),
// 3 I/O error.
#include "case/CaseSetup.hpp"
#include "case/CommandLine.hpp"
#include "core/InputError.hpp"
#include "core/ThreadWaiting.hpp"
#include "formats/ParticleFile.hpp"
#include "formats/StateFile.hpp"
#include "formats/TimeName.hpp"
#include "formulation/InitialConditions.hpp"
#include "geometry/GeometryFiles.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/MpiSession.hpp"
#include "particles/ParticleSetIO.hpp"
#include "time/RunError.hpp"
#include "time/RunTime.hpp"
#include "time/Simulation.hpp"
#include "time/StartTime.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <omp.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <utility>

namespace fs = std::filesystem;
using namespace marea;

namespace {

struct Options {
    fs::path caseDir = ".";
    std::vector<std::string> sets;
    int threads = 0;
    bool fixedThreads = false;
    bool parallel = false;
};

template <int Dim>
int runCase(const CaseSetup& setup, ParticleFileData file, const std::string& commandLine, bool followFreeCores)
{
    const DomainBounds domain{file.domainMin, file.domainMax, file.periodic};
    const StartPoint start = chooseStart(setup);
    ParticleSet<Dim> particles;
    std::optional<StateFileData> state;
    RunStart from{start.fresh, -1, file.fingerprint, commandLine, followFreeCores};
    double startTime = 0.0;
    long long step = 0;
    if (start.fresh) {
        // A restart goes on from its state whatever the geometry files say since.
        checkGeometryUnchanged(file, setup.caseDir);
        particles = particleSetFromFile<Dim>(file);
        applyInitialFields(particles, InitialFieldSet{setup.U, setup.p, setup.T}, makeEquationOfState(setup.physics),
                           vectorOf<Dim>(setup.gravity));
    } else {
        state = readStartState(start, file);
        // The exact time the state stores: the directory's name is that time rounded.
        startTime = state->time;
        step = state->step;
        from.writeIndex = state->writeIndex;
        if (startTime >= setup.control.endTime - 1e-12 * std::fabs(setup.control.endTime)) {
            // As OpenFOAM's solvers: a run already at its end has nothing to do, and that is no error.
            fmt::print("The latest state ({}/, time {:.9g}) is not before endTime {}: nothing to do\n"
                       "    (raise endTime in system/controlDict to run further)\n\nEnd\n",
                       start.timeName, startTime, setup.control.endTime);
            return 0;
        }
        particles = particleSetFromState<Dim>(*state);
        std::cout << "Restarting from " << start.state.string() << "\n";
    }
    file = ParticleFileData{}; // the particles hold all of it now: free its memory for the run
    Simulation<Dim> simulation(setup, std::move(particles), domain, startTime, step, start.fresh);
    if (state) {
        simulation.resumeIntegrator(*state);
        state.reset();
    }
    RunTime<Dim> runTime(setup, simulation, from, std::cout);
    while (runTime.loop()) runTime.step();
    runTime.end();
    return 0;
}

// OpenFOAM's Exec line: the command as typed, quoted where a word needs it.
std::string commandLineOf(int argc, char** argv)
{
    std::string line;
    for (int i = 0; i < argc; ++i) {
        const std::string word = argv[i];
        const bool quote = word.empty() || word.find_first_of(" \t'\"$") != std::string::npos;
        line += (i ? " " : "") + (quote ? "'" + word + "'" : word);
    }
    return line;
}

void printBanner()
{
    fmt::print("/*---------------------------------------------------------------------------*\\\n"
               "  marea {:<10} wcsph: weakly compressible SPH\n"
               "\\*---------------------------------------------------------------------------*/\n",
               MAREA_VERSION);
}

} // namespace

int main(int argc, char** argv)
{
    settleThreadWaiting(argv); // before any OpenMP call: libgomp reads its wait policy once
    Options options;
    CLI::App app{"wcsph: weakly compressible SPH solver of marea. Run it in a case directory "
                 "after genParticles; it writes <time>/ directories and <case>.pvd."};
    app.add_option("--case", options.caseDir, "case directory (default: the current one)");
    app.add_option("--set", options.sets, "override a dictionary entry, e.g. -set controlDict/endTime=0.1")
        ->allow_extra_args(false);
    app.add_option("--threads", options.threads,
                   "the most OpenMP threads the run uses (default: OMP_NUM_THREADS or all cores)")
        ->check(wholeNumberAtLeast(1));
    app.add_flag("--fixedThreads", options.fixedThreads,
                 "keep the thread count while other processes keep cores busy (by default the run uses fewer "
                 "threads then, between 1 and -threads: docs/performance.md)");
    app.add_flag("--parallel", options.parallel,
                 "run on the processes mpirun started, split as system/decomposeParDict says (docs/parallel.md)");
    app.set_version_flag("--version", MAREA_VERSION);
    if (const auto status = parseCommandLine(app, argc, argv)) return *status;
    if (options.threads > 0) omp_set_num_threads(options.threads);

    // MPI only where mpirun started the process: a serial run makes no MPI call at all.
    std::optional<MpiSession> mpi;
    if (options.parallel || launchedByMpirun()) mpi.emplace(argc, argv);
    const Communicator processes;
    // The master alone prints the log (as OpenFOAM's solvers).
    if (!processes.isMaster() && !std::freopen("/dev/null", "w", stdout)) return 3;
    printBanner();
    try {
        if (processes.size() > 1 && !options.parallel)
            throw InputError("command line", 0, "-parallel",
                             fmt::format("wcsph was started on {} processes without -parallel: each would run the "
                                         "whole case and write the same files",
                                         processes.size()),
                             fmt::format("add -parallel (mpirun -np {} wcsph -parallel), or run 'runParallel wcsph'",
                                         processes.size()));
        OverrideMap overrides;
        for (const auto& s : options.sets) addOverride(overrides, s);
        const fs::path particlesPath = options.caseDir / "constant" / "particles.h5";
        ParticleFileData file = readParticleFile(particlesPath);
        CaseSetup setup = readCase(options.caseDir, file.dimension, overrides);
        if (options.parallel) {
            const auto it = overrides.find(decomposeParDictName);
            setup.decomposition = readDecomposeParDict(options.caseDir, file.dimension,
                                                       it == overrides.end() ? std::vector<Override>{} : it->second);
            if (setup.decomposition->subdomains != processes.size())
                throw InputError(decomposeParDictName, setup.decomposition->subdomainsLine, "numberOfSubdomains",
                                 fmt::format("expected {} (the processes mpirun started), got {}", processes.size(),
                                             setup.decomposition->subdomains),
                                 fmt::format("set 'numberOfSubdomains: {}', or start {} processes (mpirun -np {} "
                                             "wcsph -parallel; runParallel reads the count from the file)",
                                             processes.size(), setup.decomposition->subdomains,
                                             setup.decomposition->subdomains));
        }
        const std::string commandLine = commandLineOf(argc, argv);
        const bool followFreeCores = !options.fixedThreads;
        if (file.dimension == 3) return runCase<3>(setup, std::move(file), commandLine, followFreeCores);
        return runCase<2>(setup, std::move(file), commandLine, followFreeCores);
    } catch (const InputError& e) {
        // Bad input is found alike on every process (they read the same files): the master says it.
        if (processes.isMaster()) std::cerr << "\n--> marea error: " << e.what() << "\n";
        return 1;
    } catch (const RunError& e) {
        // A failed run is agreed on by every process (Simulation), with one message.
        if (processes.isMaster()) std::cerr << "\n--> marea run failed: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "\n--> marea error: " << e.what() << "\n";
        // An error of one process only (the writes agree on theirs) would leave the others waiting.
        if (processes.parallel()) MpiSession::abort(3);
        return 3;
    }
}
