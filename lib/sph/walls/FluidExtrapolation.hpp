#pragma once
// What a wall particle sees of the fluid around it, kernel-weighted (Adami, Hu & Adams 2012,
// eq. 27): the sums that give its gauge pressure extrapolated along the body force and the mean
// fluid velocity,
//   p_w = (sum_f p_f W_wf + b . sum_f rho_f r_wf W_wf) / sum_f W_wf,  v_f = sum_f v_f W_wf / sum_f W_wf,
// r_wf = x_w - x_f, b the body force (gravity, less the wall's acceleration when it moves),
// pressures relative to the rest pressure. Both the generalised wall (every
// evaluation) and the virtual walls' hydrostatic start use it. fluidCells lists the fluid (the
// solver's list of the fluid alone, sph/walls/WallModel.hpp), maybe with walls, which are skipped.
#include "neighbours/CellList.hpp"
#include "particles/ParticleSet.hpp"

#include <cmath>

namespace marea {

template <int Dim>
struct FluidAroundWall {
    double weight = 0.0;                        // sum_f W_wf
    double gauge = 0.0;                         // sum_f (p_f - p_rest + rho_f g . r_wf) W_wf
    Vector<Dim> velocity = Vector<Dim>::Zero(); // sum_f v_f W_wf
};

template <int Dim, class Kernel>
FluidAroundWall<Dim> fluidAroundWall(const ParticleSet<Dim>& p, const CellList<Dim>& fluidCells, const Kernel& kernel,
                                     const Vector<Dim>& gravity, double restPressure, std::size_t w)
{
    FluidAroundWall<Dim> s;
    fluidCells.forEachNeighbour(p.position[w], [&](std::size_t f, const Vector<Dim>& rwf, double r) {
        if (!p.isFluid(f)) return;
        const double W = kernel.value(r);
        s.weight += W;
        s.gauge += (p.pressure[f] - restPressure + p.density[f] * gravity.dot(rwf)) * W;
        s.velocity += W * p.velocity[f];
    });
    return s;
}

} // namespace marea
