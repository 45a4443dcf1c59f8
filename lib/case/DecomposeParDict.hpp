#pragma once
// system/decomposeParDict: how `wcsph -parallel` splits a case over processes, with OpenFOAM's
// keys (docs/parallel.md):
//   numberOfSubdomains: 2
//   method: rcb                         # rcb | simple | hierarchical
//   coeffs: { n: (2 1), order: xy }     # simple and hierarchical: cuts per axis, and their order
//   balance: { every: 100, threshold: 1.1 }   # optional: re-split when max/mean load > threshold
#include "case/Dictionary.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace marea {

enum class DecompositionMethod { rcb, simple, hierarchical };

struct DecompositionSettings {
    int subdomains = 1;
    int subdomainsLine = 0; // of numberOfSubdomains, for the message on a wrong process count
    DecompositionMethod method = DecompositionMethod::rcb;
    std::vector<int> cuts;  // simple, hierarchical: subdomains along each axis
    std::vector<int> order; // the axes in the order they are cut (simple: x, y, z)
    int balanceEvery = 0;   // steps between load checks; 0: the split stays
    double balanceThreshold = 1.1;
};

inline constexpr const char* decomposeParDictName = "system/decomposeParDict";

DecompositionSettings parseDecomposeParDict(const Dictionary& dict, int dimension);
// Throws InputError when the file is missing (with what to write in it) or wrong.
DecompositionSettings readDecomposeParDict(const std::filesystem::path& caseDir, int dimension,
                                           const std::vector<Override>& overrides = {});

} // namespace marea
