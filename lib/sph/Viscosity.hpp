#pragma once
// Viscous terms of the momentum equation, as a type chosen once per run.
//  - Morris, Fox & Zhu (1997) laminar term (seed eq. 24, second part):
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
    double eta2 = 0.0;  // 0.01 h^2
};

template <bool Laminar, bool Artificial>
struct Viscosity {
    static constexpr bool laminar = Laminar;
    static constexpr bool artificial = Artificial;

    // Acceleration on i from j, added to the pressure term.
    template <int Dim>
    static Vector<Dim> term(const ViscosityCoefficients& c, double mj, double rhoi, double rhoj,
                            const Vector<Dim>& rij, double r2, const Vector<Dim>& vij,
                            const Vector<Dim>& gradW)
    {
        Vector<Dim> a = Vector<Dim>::Zero();
        if constexpr (Laminar) {
            a += (mj * 2.0 * c.mu / (rhoi * rhoj) * rij.dot(gradW) / (r2 + c.eta2)) * vij;
        }
        if constexpr (Artificial) {
            const double vr = vij.dot(rij);
            if (vr < 0.0) {
                const double muij = c.h * vr / (r2 + c.eta2);
                const double pi = (-c.alpha * c.c0 * muij + c.beta * muij * muij) / (0.5 * (rhoi + rhoj));
                a -= (mj * pi) * gradW;
            }
        }
        return a;
    }
};

using NoViscosity = Viscosity<false, false>;
using MorrisViscosity = Viscosity<true, false>;
using ArtificialViscosity = Viscosity<false, true>;
using MorrisArtificialViscosity = Viscosity<true, true>;
using AnyViscosity = std::variant<NoViscosity, MorrisViscosity, ArtificialViscosity, MorrisArtificialViscosity>;

} // namespace marea
