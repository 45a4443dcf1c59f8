#pragma once
// What the pair loop gives back: the time derivatives of every particle.
#include "core/Vector.hpp"
#include "sph/NeighbourFields.hpp"

#include <cstdint>
#include <vector>

namespace marea {

template <int Dim>
struct RateFields {
    std::vector<Vector<Dim>> acceleration; // dv/dt, zero for walls
    std::vector<double> densityRate;       // drho/dt
    std::vector<Vector<Dim>> xsph;         // XSPH velocity correction (eq. 32 of the paper), fluid only
    std::vector<double> temperatureRate;   // dT/dt with conduction
    // With the transport velocity: -(p_b/m_i) sum_j (V_i^2 + V_j^2) grad_i W_ij (Adami et al.
    // 2013, eq. 13), fluid only; empty without it.
    std::vector<Vector<Dim>> backgroundAcceleration;
    double maxAcceleration = 0.0;    // over fluid particles, for the force criterion
    std::uint64_t fluidPairs = 0;    // neighbours within the support of the fluid particles, walls included
    NeighbourFields<Dim> neighbours; // scratch of the pair loop: the neighbours' fields in cell order

    void resize(std::size_t n)
    {
        acceleration.assign(n, Vector<Dim>::Zero());
        densityRate.assign(n, 0.0);
        xsph.assign(n, Vector<Dim>::Zero());
        temperatureRate.assign(n, 0.0);
    }
};

// f(field) for every rate indexed like the particles (an optional one may be empty): a state
// keeps them, the reordering and the removal move them with the particles.
template <int Dim, class F>
void forEachField(RateFields<Dim>& r, F&& f)
{
    f(r.acceleration);
    f(r.densityRate);
    f(r.xsph);
    f(r.temperatureRate);
    f(r.backgroundAcceleration);
}

} // namespace marea
