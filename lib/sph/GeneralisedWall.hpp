#pragma once
// The generalised wall boundary of Adami, Hu & Adams (2012, JCP 231:7057): before each
// evaluation every wall particle takes the pressure of the fluid around it, extrapolated
// along the body force, and a velocity mirrored about the wall's own for a no-slip
// viscous term:
//   p_w = (sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf) / sum_f W_wf,
//   v~_w = 2 v_w - sum_f v_f W_wf / sum_f W_wf,
// with r_wf = x_w - x_f. Its density follows from p_w through the equation of state. Walls
// need several layers (genParticles' `layers`) to fill the kernel support of the fluid.
// p_w never falls below pressureFloor: a wall does not pull the fluid. The floor is zero
// absolute pressure: 0, or -p_b with the transport velocity, whose pressures are measured
// from its background pressure p_b.
#include "neighbours/CellList.hpp"
#include "particles/ParticleSet.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace marea {

template <int Dim, class Kernel, class Eos>
void updateGeneralisedWalls(ParticleSet<Dim>& p, const CellList<Dim>& cells, const Kernel& kernel, const Eos& eos,
                            const Vector<Dim>& gravity, double pressureFloor, std::vector<Vector<Dim>>& viscousVelocity)
{
    const double radius2 = kernel.radius() * kernel.radius();
    const double restPressure = eos.pressure(eos.rho0);
    const std::ptrdiff_t first = static_cast<std::ptrdiff_t>(p.fluidCount);
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(dynamic, 256)
    for (std::ptrdiff_t ii = first; ii < n; ++ii) {
        const std::size_t w = static_cast<std::size_t>(ii);
        double weight = 0.0, gauge = 0.0;
        Vector<Dim> velocity = Vector<Dim>::Zero();
        cells.forEachCandidate(p.position[w], [&](std::size_t f, const Vector<Dim>& shift) {
            if (f >= p.fluidCount) return;
            const Vector<Dim> rwf = p.position[w] - (p.position[f] + shift);
            const double r2 = rwf.squaredNorm();
            if (r2 >= radius2) return;
            const double W = kernel.value(std::sqrt(r2));
            weight += W;
            gauge += (p.pressure[f] - restPressure + p.density[f] * gravity.dot(rwf)) * W;
            velocity += W * p.velocity[f];
        });
        const std::size_t k = w - p.fluidCount;
        if (weight > 0.0) {
            p.density[w] = eos.gaugeToDensity(std::max(gauge / weight, pressureFloor - restPressure));
            viscousVelocity[k] = 2.0 * p.velocity[w] - velocity / weight;
        } else {
            p.density[w] = eos.rho0;
            viscousVelocity[k] = p.velocity[w];
        }
        p.pressure[w] = eos.pressure(p.density[w]);
    }
}

} // namespace marea
