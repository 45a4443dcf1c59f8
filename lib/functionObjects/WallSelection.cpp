#include "functionObjects/WallSelection.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace marea {

WallSelection::WallSelection(const Dictionary& dict, const std::vector<Region>& regions, const std::string& whyRequired)
{
    std::vector<std::string> wallNames;
    for (const auto& region : regions)
        if (region.kind == ParticleKind::wall) wallNames.push_back(region.name);
    const std::string valid = wallNames.empty()
                                  ? std::string("the case has no wall region")
                                  : fmt::format("wall regions of the case: {}", fmt::join(wallNames, ", "));
    if (!dict.has("region")) {
        if (!whyRequired.empty()) dict.fail("region", whyRequired, fmt::format("add region: <name>; {}", valid));
        return;
    }
    name_ = dict.getString("region");
    for (std::size_t r = 0; r < regions.size(); ++r) {
        if (regions[r].name != name_) continue;
        if (regions[r].kind != ParticleKind::wall)
            dict.fail("region", fmt::format("'{}' is a fluid region; a wall region is needed here", name_), valid);
        if (regions[r].placement == RegionPlacement::unknown)
            dict.fail("region",
                      fmt::format("the particles do not say how genParticles placed the wall '{}' (surface or "
                                  "lattice): constant/particles.h5 was written by an older genParticles",
                                  name_),
                      "run genParticles again");
        index_ = static_cast<std::int32_t>(r);
        return;
    }
    dict.fail("region", fmt::format("the case has no region '{}'", name_),
              wallNames.empty() ? valid : fmt::format("did you mean '{}'? {}", nearestWord(name_, wallNames), valid));
}

std::string WallSelection::describe() const
{
    return index_ < 0 ? std::string("all wall regions") : name_;
}

} // namespace marea
