#pragma once
// Density by summation (eq. 22 of the paper): rho_i = sum_j m_j W_ij, self included, over the fluid
// and, when they take part in the sums, the wall particles. It conserves mass exactly and
// has no drift, but it underestimates the density where the kernel support is cut (a free
// surface), so it suits confined flows (the shear-driven cavity, Poiseuille, Couette).
#include "neighbours/CellList.hpp"
#include "particles/ParticleSet.hpp"

#include <cmath>

namespace marea {

template <int Dim, class Kernel>
void sumDensity(ParticleSet<Dim>& p, const CellList<Dim>& cells, const Kernel& kernel, bool includeWalls)
{
    const double radius2 = kernel.radius() * kernel.radius();
    const std::ptrdiff_t nFluid = static_cast<std::ptrdiff_t>(p.fluidCount);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::ptrdiff_t ii = 0; ii < nFluid; ++ii) {
        const std::size_t i = static_cast<std::size_t>(ii);
        double rho = 0.0;
        cells.forEachCandidate(p.position[i], [&](std::size_t j, const Vector<Dim>& shift) {
            if (j >= p.fluidCount && !includeWalls) return;
            const double r2 = (p.position[i] - (p.position[j] + shift)).squaredNorm();
            if (r2 < radius2) rho += p.mass[j] * kernel.value(std::sqrt(r2));
        });
        p.density[i] = rho;
    }
}

} // namespace marea
