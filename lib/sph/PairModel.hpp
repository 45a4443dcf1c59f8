#pragma once
// The plain numbers the pair loop needs, gathered once per run from the settings.
#include "core/Vector.hpp"
#include "sph/RepulsiveWallForce.hpp"
#include "sph/Viscosity.hpp"

namespace marea {

template <int Dim>
struct PairModel {
    ViscosityCoefficients viscosity;
    RepulsiveWallForce repulsive{0.0, 1.0, 1.0};
    bool wallsInSums = true;     // virtual wall particles enter continuity and momentum
    bool repulsiveWalls = true;  // Monaghan's repulsive force from wall particles
    bool wallContinuity = true;  // wall density follows continuity (else set by the wall model)
    double xsphEpsilon = 0.0;
    Vector<Dim> gravity = Vector<Dim>::Zero();
};

template <int Dim>
struct RateFields {
    std::vector<Vector<Dim>> acceleration; // dv/dt, zero for walls
    std::vector<double> densityRate;       // drho/dt
    std::vector<Vector<Dim>> xsph;         // XSPH velocity correction (eq. 32), fluid only
    double maxAcceleration = 0.0;          // over fluid particles, for the force criterion

    void resize(std::size_t n)
    {
        acceleration.assign(n, Vector<Dim>::Zero());
        densityRate.assign(n, 0.0);
        xsph.assign(n, Vector<Dim>::Zero());
    }
};

} // namespace marea
