#include "time/StartTime.hpp"

#include "core/InputError.hpp"
#include "formats/TimeName.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace marea {

namespace fs = std::filesystem;

StartPoint chooseStart(const CaseSetup& setup)
{
    auto restartFrom = [&](const TimeDirectory& t) {
        return StartPoint{false, t.first, t.second, setup.caseDir / t.second / "state.h5"};
    };
    if (setup.control.startFrom == StartFrom::latestTime) {
        const auto latest = latestTime(setup.caseDir);
        if (latest && latest->first > 0.0 && fs::exists(setup.caseDir / latest->second / "state.h5"))
            return restartFrom(*latest);
        return {};
    }
    if (setup.control.startTime == 0.0) return {};
    for (const auto& entry : listTimeDirectories(setup.caseDir))
        if (std::fabs(entry.first - setup.control.startTime) <= 1e-9 * std::max(1.0, entry.first) &&
            fs::exists(setup.caseDir / entry.second / "state.h5"))
            return restartFrom(entry);
    throw InputError("system/controlDict", 0, "startTime",
                     fmt::format("no written time {} with a state.h5 to start from", setup.control.startTime),
                     "use startTime 0, startFrom latestTime, or a time listed by listTimes");
}

StateFileData readStartState(const StartPoint& start, const ParticleFileData& particles)
{
    StateFileData state = readStateFile(start.state);
    const std::string file = start.timeName + "/state.h5";
    const char* startOver = "to start over from constant/particles.h5, remove the time directories (listTimes -rm) "
                            "or set startFrom startTime and startTime 0 in system/controlDict";
    if (state.dimension != particles.dimension)
        throw InputError(
            file, 0, "dimension",
            fmt::format("the state is {}-D but constant/particles.h5 is {}-D", state.dimension, particles.dimension),
            startOver);
    // States written before the fingerprint was kept can only be compared by dx.
    const bool sameParticles = state.particlesFingerprint != 0
                                   ? state.particlesFingerprint == particles.fingerprint
                                   : std::fabs(state.dx - particles.dx) <= 1e-12 * particles.dx;
    if (!sameParticles)
        throw InputError(file, 0, "particlesFingerprint",
                         fmt::format("the state comes from other particles than constant/particles.h5 (made again "
                                     "since the run started: dx {} there, {} in the state)",
                                     particles.dx, state.dx),
                         startOver);
    return state;
}

} // namespace marea
