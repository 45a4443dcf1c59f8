#pragma once
// OpenFOAM users type single-dash long options (-case, -help, -parallel); CLI11 reads a single
// dash as a cluster of one-letter flags. The arguments are rewritten before CLI11 sees them.
#include <string>
#include <vector>

namespace marea {

// argv with "-name" and "-name=value" turned into "--name", "--name=value" for every name in
// longNames (given without dashes); other arguments are kept. The program name stays first,
// so the result can be handed to CLI11 as an argc/argv pair (see argumentPointers).
std::vector<std::string> openFoamStyleArguments(int argc, char** argv, const std::vector<std::string>& longNames);

// argv-style pointers into arguments, valid while arguments lives and is not changed.
std::vector<char*> argumentPointers(std::vector<std::string>& arguments);

} // namespace marea
