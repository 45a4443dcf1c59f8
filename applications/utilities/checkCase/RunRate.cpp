#include "RunRate.hpp"

#include "formulation/InitialConditions.hpp"
#include "particles/ParticleSetIO.hpp"
#include "time/Simulation.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>

namespace marea {

namespace {

std::string threadsWord(int n)
{
    return fmt::format("{} thread{}", n, n == 1 ? "" : "s");
}

} // namespace

std::optional<RunRate> rateFromLog(const std::filesystem::path& caseDir)
{
    std::ifstream log(caseDir / "log.wcsph");
    if (!log) return std::nullopt;
    const std::regex rateLine(R"(^(\d+) steps, (\S+) particle-steps/s(, .*)?$)");
    const std::regex threadsLine(R"(^Threads\s*: (\d+))");
    std::optional<RunRate> rate;
    std::string threads, line;
    std::smatch m;
    while (std::getline(log, line)) {
        // The header's count (a line "Threads : 1 from time ..." later says the run used fewer).
        if (std::regex_search(line, m, threadsLine) && line.find(" from time ") == std::string::npos) threads = m[1];
        if (!std::regex_match(line, m, rateLine)) continue;
        const double value = std::atof(m[2].str().c_str());
        if (std::stoll(m[1]) == 0 || !(value > 0.0)) {
            rate.reset();
            continue;
        }
        rate = RunRate{value, fmt::format("the rate of the case's last run{} (log.wcsph)",
                                          threads.empty() ? "" : " on " + threadsWord(std::stoi(threads)))};
    }
    return rate;
}

template <int Dim>
RunRate measureRate(const CaseSetup& caseSetup, const ParticleFileData& file)
{
    CaseSetup setup = caseSetup;
    setup.control.functions.clear(); // the steps call none; building them would write files
    ParticleSet<Dim> particles = particleSetFromFile<Dim>(file);
    applyInitialFields(particles, InitialFieldSet{setup.U, setup.p, setup.T}, makeEquationOfState(setup.physics),
                       vectorOf<Dim>(setup.gravity));
    const double count = static_cast<double>(particles.size());
    Simulation<Dim> simulation(setup, std::move(particles), DomainBounds{file.domainMin, file.domainMax, file.periodic},
                               0.0, 0, true);
    // The first step also builds the cell list and evaluates the first rates: it is not timed. The
    // count of timed steps depends on the case alone (about 10^6 particle-steps, half a second
    // or so), so that whether a failing step is reached does not depend on the machine.
    simulation.runSteps(1);
    const long long steps = std::clamp<long long>(std::llround(1e6 / count), 3, 200);
    const RunSummary timed = simulation.runSteps(steps);
    return {count * static_cast<double>(steps) / std::max(timed.wallSeconds, 1e-9),
            fmt::format("the rate of {} steps of the case timed here on {} (the steps alone, without writes or "
                        "function objects)",
                        steps, threadsWord(omp_get_max_threads()))};
}

template RunRate measureRate<2>(const CaseSetup&, const ParticleFileData&);
template RunRate measureRate<3>(const CaseSetup&, const ParticleFileData&);

} // namespace marea
