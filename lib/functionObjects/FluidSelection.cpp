#include "functionObjects/FluidSelection.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace marea {

FluidSelection::FluidSelection(const Dictionary& dict, const std::vector<Region>& regions)
{
    if (!dict.has("region")) return;
    name_ = dict.getString("region");
    std::vector<std::string> fluidNames;
    for (const auto& region : regions)
        if (region.kind == ParticleKind::fluid) fluidNames.push_back(region.name);
    const std::string valid = fluidNames.empty()
                                  ? std::string("the case has no fluid region")
                                  : fmt::format("fluid regions of the case: {}", fmt::join(fluidNames, ", "));
    for (std::size_t r = 0; r < regions.size(); ++r) {
        if (regions[r].name != name_) continue;
        if (regions[r].kind != ParticleKind::fluid)
            dict.fail("region", fmt::format("'{}' is a wall region; only fluid is measured", name_), valid);
        index_ = static_cast<std::int32_t>(r);
        return;
    }
    dict.fail("region", fmt::format("the case has no region '{}'", name_),
              fluidNames.empty() ? valid : fmt::format("did you mean '{}'? {}", nearestWord(name_, fluidNames), valid));
}

std::string FluidSelection::describe() const
{
    return index_ < 0 ? std::string("all fluid regions") : name_;
}

} // namespace marea
