#pragma once
// The pair sums of the transport-velocity formulation of Adami, Hu & Adams (2013, J. Comput.
// Phys. 241:292), for closed flows: the particles move with a transport velocity
//   v~_i = v_i + dt/2 a_b,i,   a_b,i = -(p_b/m_i) sum_j (V_i^2 + V_j^2) grad_i W_ij   (eqs. 13, 15)
// with V = m/rho and a constant background pressure p_b. On an even arrangement the sum is
// zero; where particles crowd or leave a gap it moves them back to an even spread. A
// background pressure in the equation of state pushes the same way, but through the momentum
// equation, where its discrete gradient is an error of the flow; here it only moves the
// particles, and the equation of state carries none (p = c0^2 (rho - rho0) in the paper).
// Moving with v~ instead of v adds to the momentum equation the divergence of
// A = rho v (v~ - v)^T:
//   dv_i/dt += (1/m_i) sum_j (V_i^2 + V_j^2) 1/2 (A_i + A_j) . grad_i W_ij          (eq. 8)
// where A . grad W = rho v ((v~ - v) . grad W). Both sums are antisymmetric in the pair, so
// they conserve momentum. Wall particles take part in a_b (sources fluid and wall), not in A:
// they do not move, their v~ - v is zero. The pressure term stays the code's,
// m_j (p_i/rho_i^2 + p_j/rho_j^2) grad W: the paper's (V_i^2 + V_j^2) p~_ij grad W / m_i,
// p~_ij = (rho_j p_i + rho_i p_j)/(rho_i + rho_j) (eqs. 7, 8), is made for density jumps
// between phases; for one fluid of equal masses the two differ by about
// m (rho_i - rho_j)(p_i - p_j)/(2 rho^3) per pair, second order in the density differences.
#include "core/Vector.hpp"

namespace marea {

// The pair loop (sph/FluidRates.hpp) gathers, per fluid particle i,
//   background = sum_j (V_i^2 + V_j^2) grad_i W_ij                      (fluid and wall j)
//   stress     = sum_j (V_i^2 + V_j^2)/2 ((v~ - v)_i . grad W rho_i v_i + (v~ - v)_j . grad W rho_j v_j)
//                                                                        (fluid j)
// and turns them into accelerations here.
template <int Dim>
struct TransportSums {
    Vector<Dim> background = Vector<Dim>::Zero();
    Vector<Dim> stress = Vector<Dim>::Zero();

    Vector<Dim> backgroundAcceleration(double backgroundPressure, double mi) const
    {
        return (-backgroundPressure / mi) * background;
    }
    Vector<Dim> stressAcceleration(double mi) const { return stress / mi; }
};

} // namespace marea
