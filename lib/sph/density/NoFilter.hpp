#pragma once
// No density filter.
#include "core/ModelEntries.hpp"
#include "sph/ModelContext.hpp"

#include <string>
#include <vector>

namespace marea {

struct NoFilter {
    static constexpr const char* name = "none";
    int every = 0;

    static std::vector<std::string> keys() { return {}; }
    static NoFilter read(const ModelEntries&, const ModelContext&) { return {}; }
    std::string describe() const { return "none"; }
    template <class... Anything>
    void apply(Anything&&...) const
    {
    }
};

} // namespace marea
