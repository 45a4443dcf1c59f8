#pragma once
// Which wall particles a function object looks at: one wall region named by the key `region`,
// or, where the function object allows it, all walls when the key is absent. The wall's
// counterpart of FluidSelection.
#include "case/Dictionary.hpp"
#include "particles/ParticleSet.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace marea {

class WallSelection {
public:
    // Stops with an InputError when `region` names no region, a fluid region or a wall whose
    // placement the particles do not carry; or, with a `whyRequired`, when it is absent.
    // whyRequired: why the function object needs a region ("wallForce needs the wall region
    // whose load it measures"); empty: all walls without the key.
    WallSelection(const Dictionary& dict, const std::vector<Region>& regions, const std::string& whyRequired = "");

    template <int Dim>
    bool contains(const ParticleSet<Dim>& particles, std::size_t i) const
    {
        return !particles.isFluid(i) && (index_ < 0 || particles.region[i] == index_);
    }

    // The region's index into the regions; -1 for all walls.
    std::int32_t index() const { return index_; }
    // For the header: the region's name, or "all wall regions".
    std::string describe() const;

private:
    std::int32_t index_ = -1;
    std::string name_;
};

} // namespace marea
