#pragma once
// Shepard density filter (zeroth-order kernel correction; section 2.6.3 of the paper, applied every
// N steps): rho_i = sum_j m_j W_ij / sum_j (m_j/rho_j) W_ij over the particles around i, self
// included: the kernel-weighted mean density. Wall particles take part when they carry a
// density (virtual and generalised walls): left out, the filter would pull the density of
// the fluid next to a wall toward that of the fluid further in, and break a hydrostatic
// balance. A uniform density is left unchanged; noise is smoothed.
#include "neighbours/CellList.hpp"
#include "particles/ParticleSet.hpp"

#include <cmath>
#include <vector>

namespace marea {

template <int Dim, class Kernel>
void applyShepardFilter(ParticleSet<Dim>& p, const CellList<Dim>& cells, const Kernel& kernel, bool includeWalls,
                        std::vector<double>& scratch)
{
    const double radius2 = kernel.radius() * kernel.radius();
    const std::ptrdiff_t nFluid = static_cast<std::ptrdiff_t>(p.fluidCount);
    scratch.resize(p.fluidCount);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::ptrdiff_t ii = 0; ii < nFluid; ++ii) {
        const std::size_t i = static_cast<std::size_t>(ii);
        double mass = 0.0, volume = 0.0;
        cells.forEachCandidate(p.position[i], [&](std::size_t j, const Vector<Dim>& shift) {
            if (j >= p.fluidCount && !includeWalls) return;
            const double r2 = (p.position[i] - (p.position[j] + shift)).squaredNorm();
            if (r2 >= radius2) return;
            const double w = kernel.value(std::sqrt(r2));
            mass += p.mass[j] * w;
            volume += p.mass[j] / p.density[j] * w;
        });
        scratch[i] = volume > 0.0 ? mass / volume : p.density[i];
    }
    std::copy(scratch.begin(), scratch.end(), p.density.begin());
}

} // namespace marea
