#pragma once
// The header of a solver log: the case, the particles and every choice of the formulation,
// in words and with the references, so that a log says how its results were made.
#include "case/CaseSetup.hpp"
#include "particles/ParticleSet.hpp"

#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace marea {

// commandLine: the Exec line; formulation: one (label, description) line per choice of the
// formulation (Formulation::describe); followingFreeCores: the thread count follows the free cores
// (core/ThreadFollower.hpp).
template <int Dim>
void printRunHeader(std::ostream& log, const CaseSetup& setup, const ParticleSet<Dim>& particles,
                    const std::string& commandLine, const std::vector<std::pair<std::string, std::string>>& formulation,
                    bool followingFreeCores);

} // namespace marea
