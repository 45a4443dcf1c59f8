#include "case/SphSchemes.hpp"

namespace marea {

SchemeSettings readSphSchemes(const std::filesystem::path& caseDir, const std::vector<Override>& overrides)
{
    return {Dictionary::fromFile(caseDir / "system" / "sphSchemes", "system/sphSchemes", overrides)};
}

} // namespace marea
