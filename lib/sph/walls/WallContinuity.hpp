#pragma once
// The density rate of virtual wall particles: their density follows the continuity equation from
// the fluid around them (Crespo et al. 2007), so a wall pushes back as the fluid presses on it.
// Walls do not move; their other rates are zero. fluidCells lists the fluid, maybe with the walls,
// which the sum skips (sph/walls/WallModel.hpp).
#include "core/ParallelFor.hpp"
#include "neighbours/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "sph/RateFields.hpp"

namespace marea::detail {

template <int Dim, class Kernel>
void wallContinuityRates(const ParticleSet<Dim>& p, const CellList<Dim>& fluidCells, const Kernel& kernel,
                         bool wallContinuity, RateFields<Dim>& out)
{
    parallelForDynamic(
        p.walls(), [&](std::size_t i) __attribute__((flatten)) {
            out.acceleration[i].setZero();
            out.xsph[i].setZero();
            out.temperatureRate[i] = 0.0;
            out.densityRate[i] = 0.0;
            if (!wallContinuity) return;
            const Vector<Dim>* const v = p.velocity.data();
            const double* const mass = p.mass.data();
            const double* const rho = p.density.data();
            const ParticleRanges ranges = p.ranges();
            const Vector<Dim> xi = p.position[i];
            const Vector<Dim> vi = v[i];
            double divergence = 0.0;
            fluidCells.forEachNeighbour(xi, [&](std::size_t j, const Vector<Dim>& rij, double r) {
                if (!ranges.isFluid(j) || r == 0.0) return;
                divergence += mass[j] / rho[j] * (vi - v[j]).dot((kernel.derivative(r) / r) * rij);
            });
            out.densityRate[i] = p.density[i] * divergence;
        });
}

} // namespace marea::detail
