#pragma once
// Shepard density filter (zeroth-order kernel correction; section 2.6.3 of the paper, applied every
// N steps): rho_i = sum_j m_j W_ij / sum_j (m_j/rho_j) W_ij over the particles around i, self
// included: the kernel-weighted mean density. Wall particles take part when they carry a
// density (virtual and generalised walls): left out, the filter would pull the density of
// the fluid next to a wall toward that of the fluid further in, and break a hydrostatic
// balance. A uniform density is left unchanged; noise is smoothed.
#include "core/ModelEntries.hpp"
#include "core/ParallelFor.hpp"
#include "neighbours/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "sph/ModelContext.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <vector>

namespace marea {

struct ShepardFilter {
    static constexpr const char* name = "shepard";
    int every = 30; // the paper applies it every 30 steps

    static std::vector<std::string> keys() { return {"every"}; }
    static ShepardFilter read(const ModelEntries& e, const ModelContext&)
    {
        return {e.integer("every", 30, 1, 1000000000)};
    }
    std::string describe() const { return fmt::format("Shepard filter every {} steps", every); }

    template <int Dim, class Kernel>
    void apply(ParticleSet<Dim>& p, const CellList<Dim>& cells, const Kernel& kernel, bool includeWalls,
               std::vector<double>& scratch) const
    {
        scratch.resize(p.size());
        parallelForDynamic(p.fluid(), [&](std::size_t i) {
            double mass = 0.0, volume = 0.0;
            cells.forEachNeighbour(p.position[i], [&](std::size_t j, const Vector<Dim>&, double r) {
                if (!includeWalls && !p.isFluid(j)) return;
                const double w = kernel.value(r);
                mass += p.mass[j] * w;
                volume += p.mass[j] / p.density[j] * w;
            });
            scratch[i] = volume > 0.0 ? mass / volume : p.density[i];
        });
        parallelFor(p.fluid(), [&](std::size_t i) { p.density[i] = scratch[i]; });
    }
};

} // namespace marea
