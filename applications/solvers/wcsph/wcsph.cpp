// wcsph: the weakly compressible SPH solver. Reads the case, starts from the particles of
// genParticles and the initial fields of 0/ (or from a written time), runs to endTime.
// Exit status: 0 done, 1 bad input, 2 the run failed (unstable, particle lost), 3 I/O error.
#include "case/CaseSetup.hpp"
#include "case/CommandLine.hpp"
#include "core/InputError.hpp"
#include "formats/ParticleFile.hpp"
#include "formats/StateFile.hpp"
#include "formats/TimeName.hpp"
#include "formulation/InitialConditions.hpp"
#include "particles/ParticleSetIO.hpp"
#include "time/RunError.hpp"
#include "time/Simulation.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <omp.h>

#include <filesystem>
#include <iostream>
#include <utility>

namespace fs = std::filesystem;
using namespace marea;

namespace {

struct Options {
    fs::path caseDir = ".";
    std::vector<std::string> sets;
    int threads = 0;
};

struct StartPoint {
    bool fresh = true;
    double time = 0.0;
    fs::path state;
};

StartPoint chooseStart(const CaseSetup& setup)
{
    if (setup.control.startFrom == StartFrom::latestTime) {
        const auto latest = latestTime(setup.caseDir);
        if (latest && fs::exists(setup.caseDir / latest->second / "state.h5") && latest->first > 0.0)
            return {false, latest->first, setup.caseDir / latest->second / "state.h5"};
        return {};
    }
    if (setup.control.startTime == 0.0) return {};
    for (const auto& [t, name] : listTimeDirectories(setup.caseDir))
        if (std::fabs(t - setup.control.startTime) <= 1e-9 * std::max(1.0, t) &&
            fs::exists(setup.caseDir / name / "state.h5"))
            return {false, t, setup.caseDir / name / "state.h5"};
    throw InputError("system/controlDict", 0, "startTime",
                     fmt::format("no written time {} with a state.h5 to start from", setup.control.startTime),
                     "use startTime 0, startFrom latestTime, or a time listed by 'ls'");
}

template <int Dim> Vector<Dim> gravityVector(const std::vector<double>& g)
{
    Vector<Dim> v;
    for (int d = 0; d < Dim; ++d) v[d] = g[static_cast<std::size_t>(d)];
    return v;
}

template <int Dim> int runCase(const CaseSetup& setup, ParticleFileData file)
{
    const DomainBounds domain{file.domainMin, file.domainMax, file.periodic};
    const StartPoint start = chooseStart(setup);
    if (start.time >= setup.control.endTime)
        throw InputError("system/controlDict", 0, "endTime",
                         fmt::format("the run starts at {} (latest written time), which is not before endTime {}",
                                     start.time, setup.control.endTime),
                         "raise endTime to run further, or remove later time directories");
    ParticleSet<Dim> particles;
    long long step = 0;
    if (start.fresh) {
        particles = particleSetFromFile<Dim>(file);
        applyInitialFields(particles, InitialFieldSet{setup.U, setup.p, setup.T}, makeEquationOfState(setup.physics),
                           gravityVector<Dim>(setup.gravity));
    } else {
        const StateFileData state = readStateFile(start.state);
        particles = particleSetFromState<Dim>(state);
        step = state.step;
        std::cout << "Restarting from " << start.state.string() << "\n";
    }
    file = ParticleFileData{}; // the particles hold all of it now: free its memory for the run
    Simulation<Dim> simulation(setup, std::move(particles), domain, start.time, step, start.fresh);
    simulation.run(std::cout);
    return 0;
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
    Options options;
    CLI::App app{"wcsph: weakly compressible SPH solver of marea. Run it in a case directory "
                 "after genParticles; it writes <time>/ directories and <case>.pvd."};
    app.add_option("--case", options.caseDir, "case directory (default: the current one)");
    app.add_option("--set", options.sets, "override a dictionary entry, e.g. -set controlDict/endTime=0.1")
        ->allow_extra_args(false);
    app.add_option("--threads", options.threads, "OpenMP threads (default: OMP_NUM_THREADS or all cores)")
        ->check(wholeNumberAtLeast(1));
    app.set_version_flag("--version", MAREA_VERSION);
    if (const auto status = parseCommandLine(app, argc, argv)) return *status;
    if (options.threads > 0) omp_set_num_threads(options.threads);

    printBanner();
    try {
        OverrideMap overrides;
        for (const auto& s : options.sets) addOverride(overrides, s);
        const fs::path particlesPath = options.caseDir / "constant" / "particles.h5";
        ParticleFileData file = readParticleFile(particlesPath);
        const CaseSetup setup = readCase(options.caseDir, file.dimension, overrides);
        if (file.dimension == 3) return runCase<3>(setup, std::move(file));
        return runCase<2>(setup, std::move(file));
    } catch (const InputError& e) {
        std::cerr << "\n--> marea error: " << e.what() << "\n";
        return 1;
    } catch (const RunError& e) {
        std::cerr << "\n--> marea run failed: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "\n--> marea error: " << e.what() << "\n";
        return 3;
    }
}
