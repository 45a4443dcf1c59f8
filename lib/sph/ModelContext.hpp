#pragma once
// What the models may need to know of the case when they are built: the particles' spacing and
// smoothing length and the physical properties. Filled once by lib/formulation.
#include <optional>

namespace marea {

struct ModelContext {
    int dimension = 2;
    double dx = 0.0;                  // initial particle spacing
    double h = 0.0;                   // smoothing length
    double rho0 = 0.0;                // reference density
    double c0 = 0.0;                  // numerical speed of sound
    double nu = 0.0;                  // kinematic viscosity; 0 when constant/physicalProperties gives none
    std::optional<double> Cv, k;      // specific heat and conductivity, for the energy equation
    bool hasTemperatureField = false; // 0/T exists
    // The walls are lattice rows behind the wall surface (else particles on it); unknown for
    // particles.h5 files that do not store the placement.
    std::optional<bool> latticeWalls;
    // The equation of state's P = B ((rho/rho0)^gamma - 1) (gamma 1, B = c0^2 rho0 for the linear one),
    // for the hydrostatic density differences of Fourtakas' diffusion.
    double eosB = 1.0, eosGamma = 1.0;

    double eta2() const { return 0.01 * h * h; } // keeps 1/(r^2 + eta^2) finite at r = 0
};

} // namespace marea
