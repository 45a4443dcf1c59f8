#pragma once
// The temperature a conducting wall particle shows the conduction sum: its prescribed one
// mirrored about the wall surface through the fluid next to it, as the generalised wall of
// Adami, Hu & Adams (2012) mirrors the velocity for no-slip:
//   T~_w = 2 T_w - sum_f T_f W_wf / sum_f W_wf = T_w - sum_f (T_f - T_w) W_wf / sum_f W_wf,
// T_w the wall's temperature of 0/T (the second form keeps T~_w = T_w exactly for a fluid
// at T_w). Lattice wall rows sit (k - 1/2) dx behind the wall surface: held at T_w they make
// the first row, dx/2 behind the surface, the isothermal boundary, and the fluid conducts as
// in a cavity dx wider; mirrored, the boundary is the surface, midway between the first wall
// and fluid rows. A wall particle with no fluid in reach keeps T_w; adiabatic ones (which
// the sum never sees) are left at T_w too.
#include "core/ParallelFor.hpp"
#include "neighbours/CellList.hpp"
#include "particles/ParticleSet.hpp"

#include <cstdint>
#include <vector>

namespace marea {

// conducts and conductionTemperature are indexed like the particles. fluidCells lists the fluid,
// maybe with the walls, which the sums skip (sph/walls/WallModel.hpp).
template <int Dim, class Kernel>
void mirrorWallTemperatures(const ParticleSet<Dim>& p, const CellList<Dim>& fluidCells, const Kernel& kernel,
                            const std::vector<std::uint8_t>& conducts, std::vector<double>& conductionTemperature)
{
    parallelForDynamic(p.walls(), [&](std::size_t w) {
        const double Tw = p.temperature[w];
        double weight = 0.0, excess = 0.0;
        if (conducts[w]) {
            fluidCells.forEachNeighbour(p.position[w], [&](std::size_t f, const Vector<Dim>&, double r) {
                if (!p.isFluid(f)) return;
                const double W = kernel.value(r);
                weight += W;
                excess += W * (p.temperature[f] - Tw);
            });
        }
        conductionTemperature[w] = weight > 0.0 ? Tw - excess / weight : Tw;
    });
}

} // namespace marea
