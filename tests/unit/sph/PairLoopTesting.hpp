#pragma once
// The one place the unit tests call the pair loop (sph/FluidRates.hpp computeRates) and name
// its viscosity types: when the pair loop's signature or the viscosity types change, the
// tests are ported here.
#include "neighbours/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "sph/FluidRates.hpp"
#include "sph/KernelRegistry.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace marea::pairLoopTesting {

// The rates of every particle of p, as the run's pair loop gives them.
template <class Visc, int Dim, class Kernel>
RateFields<Dim> ratesOf(const ParticleSet<Dim>& p, const CellList<Dim>& cells, const Kernel& kernel,
                        const PairModel<Dim>& model, const WallFields<Dim>& walls = {})
{
    RateFields<Dim> rates;
    rates.resize(p.size());
    computeRates<Dim, Kernel, Visc>(p, cells, kernel, model, walls, rates);
    return rates;
}

// The same into existing fields (for integrators that evaluate the rates in place).
template <class Visc, int Dim, class Kernel>
void ratesInto(const ParticleSet<Dim>& p, const CellList<Dim>& cells, const Kernel& kernel, const PairModel<Dim>& model,
               const WallFields<Dim>& walls, RateFields<Dim>& rates)
{
    computeRates<Dim, Kernel, Visc>(p, cells, kernel, model, walls, rates);
}

// The viscosity choices of system/sphSchemes, each as (type, its sphSchemes name).
template <class F> void forEachViscosity(F&& f)
{
    f(NoViscosity{}, "none");
    f(MorrisViscosity{}, "morris");
    f(ArtificialViscosity{}, "artificial");
    f(MorrisArtificialViscosity{}, "morrisArtificial");
}

// Whether a viscosity type has Morris's (non-central) laminar term.
template <class Visc> constexpr bool hasLaminarTerm()
{
    return Visc::laminar;
}

// Viscous coefficients for the tests: mu = 1e-3 Pa s (water), alpha = 0.1, beta = 0.2,
// c0 = 20 m/s, eta^2 = 0.01 h^2.
inline ViscosityCoefficients testViscosity(double h)
{
    return {1.0e-3, 0.1, 0.2, 20.0, h, 0.01 * h * h};
}

// A pair model with only the pair terms: no gravity, no XSPH, walls in the sums, no
// repulsive force, no pressure floor at walls (a fluid pressure below zero is kept).
template <int Dim> PairModel<Dim> pairTermsOnly(double h)
{
    PairModel<Dim> m;
    m.viscosity = testViscosity(h);
    m.gravity = Vector<Dim>::Zero();
    m.repulsiveWalls = false;
    m.wallPressureFloor = -std::numeric_limits<double>::infinity();
    return m;
}

// What the pair loop needs of the walls when they are plain virtual particles: their own
// velocity for the viscous terms, adiabatic.
template <int Dim> WallFields<Dim> virtualWalls(const ParticleSet<Dim>& p)
{
    WallFields<Dim> w;
    w.viscousVelocity.assign(p.velocity.begin() + static_cast<std::ptrdiff_t>(p.fluidCount), p.velocity.end());
    w.conducts.assign(p.wallCount(), 0);
    w.conductionTemperature.assign(p.wallCount(), 0.0);
    return w;
}

// A cell list over the bounding box of p grown by one radius, built.
template <int Dim> CellList<Dim> cellsAround(const ParticleSet<Dim>& p, double radius, int cellsPerRadius = 1)
{
    Vector<Dim> lower = p.position.front(), upper = p.position.front();
    for (const auto& x : p.position) {
        lower = lower.cwiseMin(x);
        upper = upper.cwiseMax(x);
    }
    CellList<Dim> cells(lower - Vector<Dim>::Constant(radius), upper + Vector<Dim>::Constant(radius), radius, {},
                        cellsPerRadius);
    if (cells.build(p.position)) throw std::logic_error("cellsAround: a particle outside its own bounding box");
    return cells;
}

} // namespace marea::pairLoopTesting
