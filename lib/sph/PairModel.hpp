#pragma once
// The plain numbers the pair loop needs, gathered once per run from the settings.
#include "core/Vector.hpp"
#include "sph/RepulsiveWallForce.hpp"
#include "sph/Viscosity.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

namespace marea {

// Density diffusion (delta-SPH) added to the continuity equation of fluid-fluid pairs:
//   D_i = delta h c0 sum_j psi_ji . grad_i W_ij V_j,  psi_ji = 2 (rho_j - rho_i - rhoH_ji) x_ji / (r^2 + eta^2)
// Molteni & Colagrossi (2009): rhoH = 0. Fourtakas et al. (2019): rhoH_ji is the hydrostatic
// density difference between j and i, so that diffusion leaves a fluid at rest in balance.
enum class DensityDiffusion { none, molteniColagrossi, fourtakas };

template <int Dim> struct PairModel {
    ViscosityCoefficients viscosity;
    RepulsiveWallForce repulsive{0.0, 1.0, 1.0};
    bool wallsInSums = true;    // virtual wall particles enter continuity and momentum
    bool repulsiveWalls = true; // Monaghan's repulsive force from wall particles
    bool wallContinuity = true; // wall density follows continuity (else set by the wall model)
    double xsphEpsilon = 0.0;
    Vector<Dim> gravity = Vector<Dim>::Zero();

    DensityDiffusion diffusion = DensityDiffusion::none;
    double diffusionScale = 0.0; // delta h c0
    double rho0 = 1000.0;        // hydrostatic density difference rho0 ((1 + rho0 g.x_ji / B)^(1/gamma) - 1)
    double eosB = 1.0;
    double eosGamma = 1.0;

    // Heat conduction (Cleary & Monaghan 1999; eq. 30 of the paper, divided by r^2 + 0.01 h^2):
    //   dT_i/dt = 1/Cv sum_j 4 m_j/(rho_i rho_j) k_i k_j/(k_i + k_j) (T_i - T_j) r_ij . grad_i W / (r^2 + eta^2)
    bool conduction = false;
    double conductionScale = 0.0; // 4 (k k/(k + k)) / Cv = 2 k / Cv for one fluid

    // Transport-velocity formulation (Adami, Hu & Adams 2013, see sph/TransportVelocity.hpp):
    // the background pressure p_b of eq. 13; 0 switches it off.
    double backgroundPressure = 0.0;
    // The lowest pressure a fluid particle shows a wall: 0 (a wall never pulls), -p_b with
    // the transport velocity, whose pressures are measured from the background p_b.
    double wallPressureFloor = 0.0;

    bool transportVelocity() const { return backgroundPressure > 0.0; }
};

// What the pair loop needs to know of each wall particle, indexed from the first wall one.
template <int Dim> struct WallFields {
    std::vector<Vector<Dim>> viscousVelocity;  // its own, or the no-slip mirror of the generalised wall
    std::vector<std::uint8_t> conducts;        // 1: fixed temperature, 0: adiabatic
    std::vector<double> conductionTemperature; // what conduction sees: its own, or the mirror about the wall
};

template <int Dim> struct RateFields {
    std::vector<Vector<Dim>> acceleration; // dv/dt, zero for walls
    std::vector<double> densityRate;       // drho/dt
    std::vector<Vector<Dim>> xsph;         // XSPH velocity correction (eq. 32), fluid only
    std::vector<double> temperatureRate;   // dT/dt with conduction
    // With the transport velocity: -(p_b/m_i) sum_j (V_i^2 + V_j^2) grad_i W_ij (Adami et al.
    // 2013, eq. 13), fluid only; empty without it.
    std::vector<Vector<Dim>> backgroundAcceleration;
    double maxAcceleration = 0.0;     // over fluid particles, for the force criterion
    std::vector<double> pressureTerm; // scratch of the pair loop: P/rho^2 per particle
    std::vector<double> volume;       // and m/rho

    void resize(std::size_t n)
    {
        acceleration.assign(n, Vector<Dim>::Zero());
        densityRate.assign(n, 0.0);
        xsph.assign(n, Vector<Dim>::Zero());
        temperatureRate.assign(n, 0.0);
    }
};

} // namespace marea
