#pragma once
// A half-open range of particle indices [begin, end): the owned fluid, the owned walls and, with
// a domain decomposition, the ghosts. Loops name the range they run over instead of doing
// arithmetic with the fluid count, so a new range (halos) needs no change to the loops.
#include <cstddef>

namespace marea {

struct IndexRange {
    std::size_t begin = 0, end = 0;

    std::size_t size() const { return end - begin; }
    bool empty() const { return end == begin; }
    bool contains(std::size_t i) const { return i >= begin && i < end; }
};

} // namespace marea
