#pragma once
// Viscous terms of the momentum equation, as a type chosen once per run.
//  - Morris, Fox & Zhu (1997) laminar term (eq. 24 of the paper, second part):
//      sum_j m_j (mu_i + mu_j)/(rho_i rho_j) (r_ij . gradW)/(r_ij^2 + 0.01 h^2) v_ij
//  - Monaghan (1992) artificial viscosity Pi_ij (alpha, beta), on approaching pairs only.
// Both are antisymmetric in the pair, so they conserve momentum exactly.
#include "core/Vector.hpp"

#include <variant>

namespace marea {

struct ViscosityCoefficients {
    double mu = 0.0;    // dynamic viscosity rho0 nu (Morris)
    double alpha = 0.0; // artificial viscosity
    double beta = 0.0;
    double c0 = 0.0;
    double h = 0.0;
    double eta2 = 0.0; // 0.01 h^2
};

template <bool Laminar, bool Artificial> struct Viscosity {
    static constexpr bool laminar = Laminar;
    static constexpr bool artificial = Artificial;

    // The artificial viscosity Pi_ij: it joins the pressure term, m_j (P_i/rho_i^2 +
    // P_j/rho_j^2 + Pi_ij) grad_i W_ij, so the pair costs one vector update for both.
    static double pi(const ViscosityCoefficients& c, double rhoi, double rhoj, double vDotR, double r2)
    {
        if constexpr (Artificial) {
            if (vDotR < 0.0) {
                const double muij = c.h * vDotR / (r2 + c.eta2);
                return (-c.alpha * c.c0 * muij + c.beta * muij * muij) / (0.5 * (rhoi + rhoj));
            }
        }
        (void)c, (void)rhoi, (void)rhoj, (void)vDotR, (void)r2;
        return 0.0;
    }

    // The factor of v_ij in the Morris term: m_j (mu_i + mu_j)/(rho_i rho_j) r.gradW/(r^2 + eta^2).
    static double laminarFactor(const ViscosityCoefficients& c, double mj, double rhoi, double rhoj, double rDotGrad,
                                double r2)
    {
        if constexpr (Laminar) return mj * 2.0 * c.mu / (rhoi * rhoj) * rDotGrad / (r2 + c.eta2);
        (void)c, (void)mj, (void)rhoi, (void)rhoj, (void)rDotGrad, (void)r2;
        return 0.0;
    }

    // Acceleration on i from j (the two terms together), for tests and simple callers.
    template <int Dim>
    static Vector<Dim> term(const ViscosityCoefficients& c, double mj, double rhoi, double rhoj, const Vector<Dim>& rij,
                            double r2, const Vector<Dim>& vij, const Vector<Dim>& gradW)
    {
        return laminarFactor(c, mj, rhoi, rhoj, rij.dot(gradW), r2) * vij -
               (mj * pi(c, rhoi, rhoj, vij.dot(rij), r2)) * gradW;
    }
};

using NoViscosity = Viscosity<false, false>;
using MorrisViscosity = Viscosity<true, false>;
using ArtificialViscosity = Viscosity<false, true>;
using MorrisArtificialViscosity = Viscosity<true, true>;
using AnyViscosity = std::variant<NoViscosity, MorrisViscosity, ArtificialViscosity, MorrisArtificialViscosity>;

} // namespace marea
