#pragma once
// The pair loop: the time derivatives of velocity, density and temperature of every particle.
// Each particle gathers its own sums over its neighbours (OpenMP over particles, no atomics,
// the same result for any thread count). Kernel and viscosity are template parameters, so
// the loop is compiled once per formulation with everything inlined; the optional terms
// are switched by flags that do not change during the loop.
//
//   drho_i/dt = rho_i sum_j m_j/rho_j v_ij . grad_i W_ij  (+ density diffusion)   (eq. 21 of the paper)
//   dv_i/dt   = - sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2) grad_i W_ij + viscous + F   (eq. 24,
//               with the minus sign the printed equation lacks), grad_i W_ij = W'(r) r_ij / r.
// Wall particles enter the sums (virtual particles) and/or push with Monaghan's force.
// With the transport velocity (sph/TransportVelocity.hpp) the loop also gathers the
// background-pressure acceleration and the momentum term of A = rho v (v~ - v)^T.
#include "neighbours/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "sph/PairModel.hpp"
#include "sph/TransportVelocity.hpp"

#include <cmath>

namespace marea {

template <int Dim, class Kernel, class Visc>
void computeRates(const ParticleSet<Dim>& p, const CellList<Dim>& cells, const Kernel& kernel,
                  const PairModel<Dim>& model, const WallFields<Dim>& walls, RateFields<Dim>& out)
{
    const std::size_t n = p.size();
    const std::size_t nFluid = p.fluidCount;
    const bool conduction = model.conduction && !p.temperature.empty();
    const bool xsphOn = model.xsphEpsilon > 0.0;
    const bool diffusionOn = model.diffusion != DensityDiffusion::none;
    const bool fourtakas = model.diffusion == DensityDiffusion::fourtakas;
    const bool transport = model.transportVelocity();
    const double eta2 = model.viscosity.eta2;
    const double radius2 = kernel.radius() * kernel.radius();

    // Per-particle factors, computed once instead of once per pair.
    out.pressureTerm.resize(n);
    out.volume.resize(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t jj = 0; jj < static_cast<std::ptrdiff_t>(n); ++jj) {
        const std::size_t j = static_cast<std::size_t>(jj);
        out.volume[j] = p.mass[j] / p.density[j];
        out.pressureTerm[j] = p.pressure[j] / (p.density[j] * p.density[j]);
    }
    if (transport) out.backgroundAcceleration.assign(n, Vector<Dim>::Zero());
    double maxAcceleration = 0.0;

#pragma omp parallel for schedule(dynamic, 256) reduction(max : maxAcceleration)
    for (std::ptrdiff_t ii = 0; ii < static_cast<std::ptrdiff_t>(nFluid); ++ii) {
        const std::size_t i = static_cast<std::size_t>(ii);
        // Raw pointers, declared inside the parallel loop: locals of each thread that the
        // compiler keeps in registers (shared variables of the region would be reloaded per pair).
        const Vector<Dim>* const x = p.position.data();
        const Vector<Dim>* const v = p.velocity.data();
        const Vector<Dim>* const normal = p.normal.data();
        const double* const mass = p.mass.data();
        const double* const rho = p.density.data();
        const double* const pTerm = out.pressureTerm.data();
        const double* const volume = out.volume.data();
        const double* const T = conduction ? p.temperature.data() : nullptr;
        const Vector<Dim>* const correction = transport ? p.transportCorrection.data() : nullptr;
        const Vector<Dim>* const wallVelocity = walls.viscousVelocity.data();
        const std::uint8_t* const wallConducts = walls.conducts.data();
        const double* const wallT = walls.conductionTemperature.data();
        const Vector<Dim> xi = x[i];
        const Vector<Dim> vi = v[i];
        const double rhoi = rho[i];
        const double pTermi = pTerm[i];
        // A wall never pulls: in a fluid-wall pair a fluid pressure below zero absolute (0,
        // or -p_b with the transport velocity) is taken as that, so a splash that lost
        // density does not stick to the wall.
        const double pTermiWall = std::max(pTermi, model.wallPressureFloor / (rhoi * rhoi));
        const double Ti = conduction ? T[i] : 0.0;
        const double Vi2 = volume[i] * volume[i];
        const Vector<Dim> rhoVi = transport ? Vector<Dim>(rhoi * vi) : Vector<Dim>::Zero();
        const Vector<Dim> correctioni = transport ? correction[i] : Vector<Dim>::Zero();
        Vector<Dim> acc = Vector<Dim>::Zero();
        Vector<Dim> xsph = Vector<Dim>::Zero();
        TransportSums<Dim> tvf;
        double divergence = 0.0, diffusion = 0.0, heating = 0.0;

        cells.forEachCandidate(xi, [&](std::size_t j, const Vector<Dim>& shift) {
            const Vector<Dim> rij = xi - (x[j] + shift);
            const double r2 = rij.squaredNorm();
            if (r2 >= radius2 || j == i) return;
            const double r = std::sqrt(r2);
            const bool fluidNeighbour = j < nFluid;
            if (fluidNeighbour || model.wallsInSums) {
                double w = 0.0, dWdr = 0.0;
                kernel.evaluate(r, w, dWdr);
                const Vector<Dim> gradW = (r > 0.0 ? dWdr / r : 0.0) * rij;
                const Vector<Dim> vij = vi - v[j];
                const double mj = mass[j];
                const double rDotGrad = rij.dot(gradW); // r W'(r) < 0
                divergence += volume[j] * vij.dot(gradW);
                // The viscous velocity of a wall particle may differ from the one continuity
                // sees (the no-slip mirror of the generalised wall).
                const Vector<Dim> vijViscous = fluidNeighbour ? vij : Vector<Dim>(vi - wallVelocity[j - nFluid]);
                const double pressure = (fluidNeighbour ? pTermi : pTermiWall) + pTerm[j] +
                                        Visc::pi(model.viscosity, rhoi, rho[j], vijViscous.dot(rij), r2);
                acc -= (mj * pressure) * gradW;
                if constexpr (Visc::laminar)
                    acc += Visc::laminarFactor(model.viscosity, mj, rhoi, rho[j], rDotGrad, r2) * vijViscous;
                if (xsphOn && fluidNeighbour) xsph -= (volume[j] * w) * vij;
                if (diffusionOn && fluidNeighbour) {
                    double difference = rho[j] - rhoi;
                    if (fourtakas) {
                        const double hydrostatic = model.rho0 * model.gravity.dot(-rij); // rho0 g . x_ji
                        difference -=
                            model.rho0 * (std::pow(1.0 + hydrostatic / model.eosB, 1.0 / model.eosGamma) - 1.0);
                    }
                    diffusion -= 2.0 * difference * rDotGrad / (r2 + eta2) * volume[j];
                }
                if (conduction && (fluidNeighbour || wallConducts[j - nFluid])) {
                    // A conducting wall shows the temperature of its wall model (MirroredWallTemperature.hpp).
                    const double Tj = fluidNeighbour ? T[j] : wallT[j - nFluid];
                    heating += mj / (rhoi * rho[j]) * (Ti - Tj) * rDotGrad / (r2 + eta2);
                }
                if (transport) {
                    const double volumes2 = Vi2 + volume[j] * volume[j];
                    tvf.addBackground(volumes2, gradW);
                    if (fluidNeighbour)
                        tvf.addStress(volumes2, rhoVi, correctioni, rho[j] * v[j], correction[j], gradW);
                }
            }
            if (!fluidNeighbour && model.repulsiveWalls) {
                const Vector<Dim>& nj = normal[j];
                const double y = rij.dot(nj);
                const double xt = (rij - y * nj).norm();
                acc += (mass[j] / (mass[i] + mass[j]) * model.repulsive.magnitude(y, xt)) * nj;
            }
        });

        if (transport) {
            acc += tvf.stressAcceleration(mass[i]);
            out.backgroundAcceleration[i] = tvf.backgroundAcceleration(model.backgroundPressure, mass[i]);
        }
        acc += model.gravity;
        out.acceleration[i] = acc;
        out.densityRate[i] = rhoi * divergence + model.diffusionScale * diffusion;
        out.temperatureRate[i] = model.conductionScale * heating;
        out.xsph[i] = model.xsphEpsilon * xsph;
        maxAcceleration = std::max(maxAcceleration, acc.norm());
    }

    // Virtual wall particles: their density follows the continuity equation from the fluid
    // around them (Crespo 2008), so a wall pushes back as the fluid presses on it.
    const bool wallContinuity = model.wallsInSums && model.wallContinuity;
#pragma omp parallel for schedule(dynamic, 256)
    for (std::ptrdiff_t ii = static_cast<std::ptrdiff_t>(nFluid); ii < static_cast<std::ptrdiff_t>(n); ++ii) {
        const std::size_t i = static_cast<std::size_t>(ii);
        const Vector<Dim>* const x = p.position.data();
        const Vector<Dim>* const v = p.velocity.data();
        const double* const rho = p.density.data();
        const double* const volume = out.volume.data();
        out.acceleration[i].setZero();
        out.xsph[i].setZero();
        out.temperatureRate[i] = 0.0;
        out.densityRate[i] = 0.0;
        if (!wallContinuity) continue;
        const Vector<Dim> xi = x[i];
        const Vector<Dim> vi = v[i];
        double divergence = 0.0;
        cells.forEachCandidate(xi, [&](std::size_t j, const Vector<Dim>& shift) {
            if (j >= nFluid) return;
            const Vector<Dim> rij = xi - (x[j] + shift);
            const double r2 = rij.squaredNorm();
            if (r2 >= radius2 || r2 == 0.0) return;
            const double r = std::sqrt(r2);
            divergence += volume[j] * (vi - v[j]).dot((kernel.derivative(r) / r) * rij);
        });
        out.densityRate[i] = rho[i] * divergence;
    }
    out.maxAcceleration = maxAcceleration;
}

} // namespace marea
