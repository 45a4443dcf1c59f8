#pragma once
// Which fluid particles a function object looks at: all of them, or one fluid region named
// by the optional key `region` (a case may hold several bodies of fluid).
#include "case/Dictionary.hpp"
#include "particles/ParticleSet.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace marea {

class FluidSelection {
public:
    // Stops with an InputError when `region` names no region, or a wall region.
    FluidSelection(const Dictionary& dict, const std::vector<Region>& regions);

    template <int Dim>
    bool contains(const ParticleSet<Dim>& particles, std::size_t i) const
    {
        return particles.fluid().contains(i) && (index_ < 0 || particles.region[i] == index_);
    }

    // For the header: the region's name, or "all fluid regions".
    std::string describe() const;

private:
    std::int32_t index_ = -1;
    std::string name_;
};

} // namespace marea
