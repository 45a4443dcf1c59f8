#pragma once
// The pair loop: the time derivatives of velocity and density of every particle.
// Each particle gathers its own sums over its neighbours (OpenMP over particles, no atomics,
// the same result for any thread count). Kernel and viscosity are template parameters, so
// the loop is compiled once per formulation with everything inlined.
//
//   drho_i/dt = rho_i sum_j m_j/rho_j v_ij . grad_i W_ij                       (seed eq. 21)
//   dv_i/dt   = - sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2) grad_i W_ij + viscous + F   (eq. 24,
//               sign as corrected in ARCHITECTURE.md), grad_i W_ij = W'(r) r_ij / r.
// Wall particles enter the sums (virtual particles) and/or push with Monaghan's force.
#include "neighbours/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "sph/PairModel.hpp"

#include <cmath>

namespace marea {

template <int Dim, class Kernel, class Visc>
void computeRates(const ParticleSet<Dim>& p, const CellList<Dim>& cells, const Kernel& kernel,
                  const PairModel<Dim>& model, const WallFields<Dim>& walls, RateFields<Dim>& out)
{
    const bool conduction = model.conduction && !p.temperature.empty();
    const double eta2 = model.viscosity.eta2;
    const double radius2 = kernel.radius() * kernel.radius();
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
    const std::ptrdiff_t nFluid = static_cast<std::ptrdiff_t>(p.fluidCount);
    double maxAcceleration = 0.0;

#pragma omp parallel for schedule(dynamic, 256) reduction(max : maxAcceleration)
    for (std::ptrdiff_t ii = 0; ii < nFluid; ++ii) {
        const std::size_t i = static_cast<std::size_t>(ii);
        const Vector<Dim> xi = p.position[i];
        const Vector<Dim> vi = p.velocity[i];
        const double rhoi = p.density[i];
        const double pOverRho2i = p.pressure[i] / (rhoi * rhoi);
        Vector<Dim> acc = Vector<Dim>::Zero();
        Vector<Dim> xsph = Vector<Dim>::Zero();
        double divergence = 0.0, diffusion = 0.0, heating = 0.0;
        const double Ti = conduction ? p.temperature[i] : 0.0;

        cells.forEachCandidate(xi, [&](std::size_t j, const Vector<Dim>& shift) {
            const Vector<Dim> rij = xi - (p.position[j] + shift);
            const double r2 = rij.squaredNorm();
            if (r2 >= radius2 || j == i) return;
            const double r = std::sqrt(r2);
            const double mj = p.mass[j];
            const bool fluidNeighbour = j < p.fluidCount;
            if (fluidNeighbour || model.wallsInSums) {
                const Vector<Dim> gradW = (r > 0.0 ? kernel.derivative(r) / r : 0.0) * rij;
                const Vector<Dim> vij = vi - p.velocity[j];
                const double rhoj = p.density[j];
                divergence += mj / rhoj * vij.dot(gradW);
                // A wall never pulls: in a fluid-wall pair a fluid pressure below zero is
                // taken as zero, so a splash that lost density does not stick to the wall.
                const double pi = fluidNeighbour ? pOverRho2i : std::max(pOverRho2i, 0.0);
                acc -= (mj * (pi + p.pressure[j] / (rhoj * rhoj))) * gradW;
                const Vector<Dim> vijViscous =
                    fluidNeighbour ? vij : Vector<Dim>(vi - walls.viscousVelocity[j - p.fluidCount]);
                acc += Visc::term(model.viscosity, mj, rhoi, rhoj, rij, r2, vijViscous, gradW);
                if (fluidNeighbour && model.xsphEpsilon > 0.0)
                    xsph -= (mj / rhoj * kernel.value(r)) * vij;
                const double rDotGrad = rij.dot(gradW); // r W'(r) < 0
                if (fluidNeighbour && model.diffusion != DensityDiffusion::none) {
                    double difference = rhoj - rhoi;
                    if (model.diffusion == DensityDiffusion::fourtakas) {
                        const double hydrostatic = model.rho0 * model.gravity.dot(-rij); // rho0 g . x_ji
                        difference -= model.rho0 * (std::pow(1.0 + hydrostatic / model.eosB, 1.0 / model.eosGamma) - 1.0);
                    }
                    diffusion -= 2.0 * difference * rDotGrad / (r2 + eta2) * (mj / rhoj);
                }
                if (conduction && (fluidNeighbour || walls.conducts[j - p.fluidCount]))
                    heating += mj / (rhoi * rhoj) * (Ti - p.temperature[j]) * rDotGrad / (r2 + eta2);
            }
            if (!fluidNeighbour && model.repulsiveWalls) {
                const Vector<Dim>& nj = p.normal[j];
                const double y = rij.dot(nj);
                const double xt = (rij - y * nj).norm();
                acc += (mj / (p.mass[i] + mj) * model.repulsive.magnitude(y, xt)) * nj;
            }
        });

        acc += model.gravity;
        out.acceleration[i] = acc;
        out.densityRate[i] = rhoi * divergence + model.diffusionScale * diffusion;
        out.temperatureRate[i] = model.conductionScale * heating;
        out.xsph[i] = model.xsphEpsilon * xsph;
        maxAcceleration = std::max(maxAcceleration, acc.norm());
    }

    // Virtual wall particles: their density follows the continuity equation from the fluid
    // around them (Crespo 2008), so a wall pushes back as the fluid presses on it.
#pragma omp parallel for schedule(dynamic, 256)
    for (std::ptrdiff_t ii = nFluid; ii < n; ++ii) {
        const std::size_t i = static_cast<std::size_t>(ii);
        out.acceleration[i].setZero();
        out.xsph[i].setZero();
        out.temperatureRate[i] = 0.0;
        if (!model.wallsInSums || !model.wallContinuity) {
            out.densityRate[i] = 0.0;
            continue;
        }
        const Vector<Dim> xi = p.position[i];
        const Vector<Dim> vi = p.velocity[i];
        double divergence = 0.0;
        cells.forEachCandidate(xi, [&](std::size_t j, const Vector<Dim>& shift) {
            if (j >= p.fluidCount) return;
            const Vector<Dim> rij = xi - (p.position[j] + shift);
            const double r2 = rij.squaredNorm();
            if (r2 >= radius2 || r2 == 0.0) return;
            const double r = std::sqrt(r2);
            const Vector<Dim> gradW = (kernel.derivative(r) / r) * rij;
            divergence += p.mass[j] / p.density[j] * (vi - p.velocity[j]).dot(gradW);
        });
        out.densityRate[i] = p.density[i] * divergence;
    }
    out.maxAcceleration = maxAcceleration;
}

} // namespace marea
