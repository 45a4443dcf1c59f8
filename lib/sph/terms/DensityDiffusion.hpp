#pragma once
// Density diffusion (delta-SPH) of the continuity equation, fluid-fluid pairs only:
//   D_i = delta h c0 sum_j psi_ji . grad_i W_ij V_j,  psi_ji = 2 (rho_j - rho_i - rhoH_ji) x_ji / (r^2 + eta^2)
// Molteni & Colagrossi (2009): rhoH = 0. Fourtakas et al. (2019): rhoH_ji is the hydrostatic density
// difference between j and i, rho0 ((1 + rho0 g.x_ji / B)^(1/gamma) - 1), so that diffusion leaves a
// fluid at rest in balance. The models that set it up are in sph/density/.
#include "core/Pack.hpp"
#include "core/Vector.hpp"

#include <cmath>

namespace marea {

template <int Dim>
struct DensityDiffusion {
    bool on = false;
    bool hydrostatic = false; // Fourtakas' correction
    double scale = 0.0;       // delta h c0
    double rho0 = 1000.0;
    double eosB = 1.0; // the equation of state's B and gamma, for rhoH
    double eosGamma = 1.0;
    Vector<Dim> gravity = Vector<Dim>::Zero();

    // The pair's share of the sum (without the factor delta h c0); gDotRij = g . r_ij. T is double
    // or Pack (core/Pack.hpp).
    template <class T>
    T pairSum(T rhoi, T rhoj, T gDotRij, T rDotGrad, T r2, double eta2, T volumej) const
    {
        T difference = rhoj - rhoi;
        if (hydrostatic) {
            const T rhoGx = rho0 * -gDotRij; // rho0 g . x_ji
            const double b = eosB, exponent = 1.0 / eosGamma;
            difference -= rho0 * (eachLane(1.0 + rhoGx / b, [=](double x) { return std::pow(x, exponent); }) - 1.0);
        }
        return -2.0 * difference * rDotGrad / (r2 + eta2) * volumej;
    }
};

} // namespace marea
