#pragma once
// The density diffusion models of sphSchemes' `density: { diffusion: { type, delta } }`; each sets
// up the pair loop's diffusion term (sph/terms/DensityDiffusion.hpp) with delta h c0.
#include "core/ModelEntries.hpp"
#include "sph/ModelContext.hpp"
#include "sph/PairTerms.hpp"

#include <fmt/format.h>

#include <string>
#include <vector>

namespace marea {

struct NoDensityDiffusion {
    static constexpr const char* name = "none";
    static std::vector<std::string> keys() { return {}; }
    static NoDensityDiffusion read(const ModelEntries&, const ModelContext&) { return {}; }
    std::string describe() const { return "none"; }
    template <int Dim>
    void configure(PairTerms<Dim>&) const
    {
    }
};

// Molteni & Colagrossi (2009): the plain density difference.
struct MolteniColagrossiDiffusion {
    static constexpr const char* name = "molteniColagrossi";
    double delta = 0.1, scale = 0.0;

    static std::vector<std::string> keys() { return {"delta"}; }
    static MolteniColagrossiDiffusion read(const ModelEntries& e, const ModelContext& c)
    {
        const double delta = e.number("delta", 0.1, 0.0, 1.0);
        return {delta, delta * c.h * c.c0};
    }
    std::string describe() const { return fmt::format("Molteni & Colagrossi (2009), delta = {:g}", delta); }
    template <int Dim>
    void configure(PairTerms<Dim>& t) const
    {
        t.diffusion.on = true;
        t.diffusion.hydrostatic = false;
        t.diffusion.scale = scale;
    }
};

// Fourtakas et al. (2019): the density difference less its hydrostatic part, so a fluid at rest
// stays in balance.
struct FourtakasDiffusion {
    static constexpr const char* name = "fourtakas";
    double delta = 0.1, scale = 0.0, rho0 = 1000.0, eosB = 1.0, eosGamma = 1.0;

    static std::vector<std::string> keys() { return {"delta"}; }
    static FourtakasDiffusion read(const ModelEntries& e, const ModelContext& c)
    {
        const double delta = e.number("delta", 0.1, 0.0, 1.0);
        return {delta, delta * c.h * c.c0, c.rho0, c.eosB, c.eosGamma};
    }
    std::string describe() const { return fmt::format("Fourtakas et al. (2019), delta = {:g}", delta); }
    template <int Dim>
    void configure(PairTerms<Dim>& t) const
    {
        t.diffusion.on = true;
        t.diffusion.hydrostatic = true;
        t.diffusion.scale = scale;
        t.diffusion.setEquationOfState(rho0, eosB, eosGamma);
        t.diffusion.gravity = t.gravity;
    }
};

} // namespace marea
