#pragma once
// The pair loop: the time derivatives of velocity, density and temperature of every particle.
// Each particle gathers its own sums over its neighbours (no scatter, no atomics: the same result
// for any thread count). Kernel and viscosity are template parameters, so the loop is compiled
// once per pair of them with everything inlined; the other terms are switched by the members of
// PairTerms, which do not change during the loop.
//
//   drho_i/dt = rho_i sum_j m_j/rho_j v_ij . grad_i W_ij  (+ density diffusion)     (eq. 21 of the paper)
//   dv_i/dt   = - sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) grad_i W_ij + viscous + F   (eq. 24,
//               with the minus sign the printed equation lacks), grad_i W_ij = W'(r) r_ij / r.
// Wall particles enter the sums (virtual particles) and/or push with Monaghan's force.
// With the transport velocity (sph/TransportVelocity.hpp) the loop also gathers the
// background-pressure acceleration and the momentum term of A = rho v (v~ - v)^T.
#include "core/ParallelFor.hpp"
#include "neighbours/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "sph/PairTerms.hpp"
#include "sph/TransportVelocity.hpp"

#include <cmath>

namespace marea {

namespace detail {

// P/rho^2 and m/rho of every particle, once instead of once per pair.
template <int Dim>
void perParticleFactors(const ParticleSet<Dim>& p, RateFields<Dim>& out)
{
    out.pressureTerm.resize(p.size());
    out.volume.resize(p.size());
    parallelFor(p.all(), [&](std::size_t j) {
        out.volume[j] = p.mass[j] / p.density[j];
        out.pressureTerm[j] = p.pressure[j] / (p.density[j] * p.density[j]);
    });
}

// Virtual wall particles: their density follows the continuity equation from the fluid around
// them (Crespo 2008), so a wall pushes back as the fluid presses on it. Walls do not move.
template <int Dim, class Kernel>
void wallRates(const ParticleSet<Dim>& p, const CellList<Dim>& cells, const Kernel& kernel, bool wallContinuity,
               RateFields<Dim>& out)
{
    parallelForDynamic(
        p.walls(), [&](std::size_t i) __attribute__((flatten)) {
            out.acceleration[i].setZero();
            out.xsph[i].setZero();
            out.temperatureRate[i] = 0.0;
            out.densityRate[i] = 0.0;
            if (!wallContinuity) return;
            const Vector<Dim>* const v = p.velocity.data();
            const double* const volume = out.volume.data();
            const ParticleRanges ranges = p.ranges();
            const Vector<Dim> xi = p.position[i];
            const Vector<Dim> vi = v[i];
            double divergence = 0.0;
            cells.forEachNeighbour(xi, [&](std::size_t j, const Vector<Dim>& rij, double r) {
                if (!ranges.isFluid(j) || r == 0.0) return;
                divergence += volume[j] * (vi - v[j]).dot((kernel.derivative(r) / r) * rij);
            });
            out.densityRate[i] = p.density[i] * divergence;
        });
}

} // namespace detail

template <int Dim, class Kernel, class Viscosity>
void computeRates(const ParticleSet<Dim>& p, const CellList<Dim>& cells, const Kernel& kernel,
                  const Viscosity& viscosity, const PairTerms<Dim>& terms, const WallFields<Dim>& walls,
                  RateFields<Dim>& out)
{
    const bool conduction = terms.conduction && !p.temperature.empty();
    const bool xsphOn = terms.xsphEpsilon > 0.0;
    const bool diffusionOn = terms.diffusion.on;
    const bool transport = terms.transportVelocity();
    const double eta2 = terms.eta2;

    detail::perParticleFactors(p, out);
    if (transport) out.backgroundAcceleration.assign(p.size(), Vector<Dim>::Zero());

    // flatten: the neighbour visit and the pair body are inlined into the per-particle body
    // (GCC's inliner otherwise leaves the body a call per pair: 20% slower, measured).
    out.maxAcceleration = parallelMaxDynamic(
        p.fluid(), [&](std::size_t i) __attribute__((flatten)) {
            // Raw pointers, local to each call: the compiler keeps them in registers (members of a
            // shared object would be reloaded per pair).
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
            const ParticleRanges ranges = p.ranges();
            const Vector<Dim> xi = p.position[i];
            const Vector<Dim> vi = v[i];
            const double rhoi = rho[i];
            const double pTermi = pTerm[i];
            // A wall never pulls: in a fluid-wall pair a fluid pressure below zero absolute (0,
            // or -p_b with the transport velocity) is taken as that, so a splash that lost
            // density does not stick to the wall.
            const double pTermiWall = std::max(pTermi, terms.wallPressureFloor / (rhoi * rhoi));
            const double Ti = conduction ? T[i] : 0.0;
            const double Vi2 = volume[i] * volume[i];
            const Vector<Dim> rhoVi = transport ? Vector<Dim>(rhoi * vi) : Vector<Dim>::Zero();
            const Vector<Dim> correctioni = transport ? correction[i] : Vector<Dim>::Zero();

            // The sums of particle i, one per term.
            Vector<Dim> acc = Vector<Dim>::Zero();
            Vector<Dim> xsph = Vector<Dim>::Zero();
            TransportSums<Dim> tvf;
            double divergence = 0.0, diffusion = 0.0, heating = 0.0;

            cells.forEachNeighbour(xi, [&](std::size_t j, const Vector<Dim>& rij, double r) {
                if (j == i) return;
                const bool fluidNeighbour = ranges.isFluid(j);
                if (fluidNeighbour || terms.wallsInSums) {
                    const double r2 = rij.squaredNorm();
                    double w = 0.0, dWdr = 0.0;
                    kernel.evaluate(r, w, dWdr);
                    const Vector<Dim> gradW = (r > 0.0 ? dWdr / r : 0.0) * rij;
                    const Vector<Dim> vij = vi - v[j];
                    const double mj = mass[j];
                    const double rDotGrad = rij.dot(gradW); // r W'(r) < 0
                    // The viscous velocity of a wall particle may differ from the one continuity
                    // sees (the no-slip mirror of the generalised wall).
                    const Vector<Dim> vijViscous = fluidNeighbour ? vij : Vector<Dim>(vi - wallVelocity[j]);

                    // continuity
                    divergence += volume[j] * vij.dot(gradW);
                    // pressure, with the viscosity that acts along grad W (artificial)
                    const double pressure = (fluidNeighbour ? pTermi : pTermiWall) + pTerm[j] +
                                            viscosity.pi(rhoi, rho[j], vijViscous.dot(rij), r2);
                    acc -= (mj * pressure) * gradW;
                    // the viscosity that acts along v_ij (Morris)
                    if constexpr (Viscosity::laminar)
                        acc += viscosity.laminarFactor(mj, rhoi, rho[j], rDotGrad, r2) * vijViscous;
                    // XSPH
                    if (xsphOn && fluidNeighbour) xsph -= (volume[j] * w) * vij;
                    // density diffusion
                    if (diffusionOn && fluidNeighbour)
                        diffusion += terms.diffusion.pairSum(rhoi, rho[j], rij, rDotGrad, r2, eta2, volume[j]);
                    // heat conduction; a conducting wall shows the temperature of its wall model
                    if (conduction && (fluidNeighbour || wallConducts[j])) {
                        const double Tj = fluidNeighbour ? T[j] : wallT[j];
                        heating += mj / (rhoi * rho[j]) * (Ti - Tj) * rDotGrad / (r2 + eta2);
                    }
                    // transport velocity
                    if (transport) {
                        const double volumes2 = Vi2 + volume[j] * volume[j];
                        tvf.addBackground(volumes2, gradW);
                        if (fluidNeighbour)
                            tvf.addStress(volumes2, rhoVi, correctioni, rho[j] * v[j], correction[j], gradW);
                    }
                }
                // Monaghan's repulsive wall force
                if (!fluidNeighbour && terms.repulsiveWalls) {
                    const Vector<Dim>& nj = normal[j];
                    const double y = rij.dot(nj);
                    const double xt = (rij - y * nj).norm();
                    acc += (mass[j] / (mass[i] + mass[j]) * terms.repulsive.magnitude(y, xt)) * nj;
                }
            });

            if (transport) {
                acc += tvf.stressAcceleration(mass[i]);
                out.backgroundAcceleration[i] = tvf.backgroundAcceleration(terms.backgroundPressure, mass[i]);
            }
            acc += terms.gravity;
            out.acceleration[i] = acc;
            out.densityRate[i] = rhoi * divergence + terms.diffusion.scale * diffusion;
            out.temperatureRate[i] = terms.conductionScale * heating;
            out.xsph[i] = terms.xsphEpsilon * xsph;
            return acc.norm();
        });

    detail::wallRates(p, cells, kernel, terms.wallsInSums && terms.wallContinuity, out);
}

} // namespace marea
