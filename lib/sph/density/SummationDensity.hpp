#pragma once
// Density by summation (eq. 22 of the paper): rho_i = sum_j m_j W_ij, self included, over the fluid
// and, when they take part in the sums, the wall particles. It conserves mass exactly and
// has no drift, but it underestimates the density where the kernel support is cut (a free
// surface), so it suits confined flows (the shear-driven cavity, Poiseuille, Couette).
#include "core/ParallelFor.hpp"
#include "neighbours/CellList.hpp"
#include "particles/ParticleSet.hpp"

namespace marea {

template <int Dim, class Kernel>
void sumDensity(ParticleSet<Dim>& p, const CellList<Dim>& cells, const Kernel& kernel, bool includeWalls)
{
    parallelForDynamic(p.fluid(), [&](std::size_t i) {
        double rho = 0.0;
        cells.forEachNeighbour(p.position[i], [&](std::size_t j, const Vector<Dim>&, double r) {
            if (includeWalls || p.isFluid(j)) rho += p.mass[j] * kernel.value(r);
        });
        p.density[i] = rho;
    });
}

} // namespace marea
