#pragma once
// Where a run starts, the one choice wcsph and checkCase both make: the initial fields of 0/,
// or the state.h5 of a written time (startFrom latestTime: the newest with one; startFrom
// startTime: the one named). A restart resumes at the exact time the state stores, not at
// the time its directory's name reads as.
#include "case/CaseSetup.hpp"
#include "formats/ParticleFile.hpp"
#include "formats/StateFile.hpp"

#include <filesystem>
#include <string>

namespace marea {

struct StartPoint {
    bool fresh = true;
    double time = 0.0;           // as the directory's name reads; readStartState has the exact one
    std::string timeName = "0";  // the directory
    std::filesystem::path state; // <time>/state.h5; empty for a fresh start
};

// Throws InputError when startFrom startTime names a time with no state.h5.
StartPoint chooseStart(const CaseSetup& setup);

// The state of a restart, checked against constant/particles.h5: the same dimension, and the
// same particles it started from (a particles.h5 made again since, with another dx say, is
// refused with how to start over).
StateFileData readStartState(const StartPoint& start, const ParticleFileData& particles);

} // namespace marea
