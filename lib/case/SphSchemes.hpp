#pragma once
// system/sphSchemes: the formulation of a case, chosen once at start (like fvSchemes). The file
// is read here; its models are read from it, each by itself, in lib/formulation (and the
// integrator in lib/time), so this module needs to know none of them.
#include "case/Dictionary.hpp"

#include <filesystem>
#include <vector>

namespace marea {

struct SchemeSettings {
    Dictionary dict = Dictionary::fromString("{}", "system/sphSchemes"); // with the -set overrides applied
};

SchemeSettings readSphSchemes(const std::filesystem::path& caseDir, const std::vector<Override>& overrides = {});

} // namespace marea
