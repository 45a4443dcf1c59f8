#pragma once
// What every wall model offers (a type per model, chosen once per run; they are listed in
// lib/formulation/WallRegistry.hpp). A wall is its own system: the fluid's pair loop is the same
// for every model, which only says how the wall particles take part in it (PairTerms) and
// updates their state before each evaluation.
//   static name, keys(), read(entries, context)   how sphSchemes names it and reads its entries
//   describe()                                    the log's line
//   configure(PairTerms&)                         wall particles in the sums? density by continuity?
//                                                 repulsive force?
//   initialise(particles, cells, kernel, eos, g)  at a fresh start (before the first step)
//   beforeRates(particles, cells, kernel, eos, g, floor, walls)  before every evaluation
#include "core/ModelEntries.hpp"
#include "sph/ModelContext.hpp"
#include "sph/PairTerms.hpp"

#include <string>
#include <vector>

namespace marea {

struct WallModel {
    static std::vector<std::string> keys() { return {}; }
    template <class... Anything>
    void initialise(Anything&&...) const
    {
    }
    template <class... Anything>
    void beforeRates(Anything&&...) const
    {
    }
};

} // namespace marea
