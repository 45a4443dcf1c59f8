#pragma once
// Monaghan's (1989) predictor-corrector, second order (the midpoint rule):
//   predictor  phi* = phi^n + dt/2 dphi/dt(n)           (v, rho; x moves with v + XSPH)
//   corrector  phi^{n+1} = phi^n + dt dphi/dt(n+1/2),   x^{n+1} = x^n + dt (v^{n+1/2} + xsph)
// Wall particles keep their position and velocity; their density follows continuity and is
// kept at or above rho0 so a wall never pulls fluid into it (as DualSPHysics does).
#include "particles/ParticleSet.hpp"
#include "sph/PairModel.hpp"

#include <algorithm>
#include <vector>

namespace marea {

template <int Dim>
class PredictorCorrector {
public:
    // evaluate(rates) recomputes the rates for the particles' current state. On entry
    // `rates` holds the rates at time n; on return, those at n+1.
    template <class Evaluate>
    void step(ParticleSet<Dim>& p, double dt, double wallDensityFloor, RateFields<Dim>& rates,
              Evaluate&& evaluate)
    {
        const std::size_t n = p.size();
        x0_.assign(p.position.begin(), p.position.end());
        v0_.assign(p.velocity.begin(), p.velocity.end());
        rho0_.assign(p.density.begin(), p.density.end());

        advance(p, 0.5 * dt, rates, wallDensityFloor, n);
        evaluate(rates);
        advance(p, dt, rates, wallDensityFloor, n);
    }

private:
    void advance(ParticleSet<Dim>& p, double dt, const RateFields<Dim>& rates, double floor, std::size_t n)
    {
        const std::ptrdiff_t nFluid = static_cast<std::ptrdiff_t>(p.fluidCount);
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t ii = 0; ii < nFluid; ++ii) {
            const std::size_t i = static_cast<std::size_t>(ii);
            const Vector<Dim> vHalf = v0_[i] + (0.5 * dt) * rates.acceleration[i];
            p.velocity[i] = v0_[i] + dt * rates.acceleration[i];
            p.density[i] = rho0_[i] + dt * rates.densityRate[i];
            p.position[i] = x0_[i] + dt * (vHalf + rates.xsph[i]);
        }
        for (std::size_t i = p.fluidCount; i < n; ++i)
            p.density[i] = std::max(rho0_[i] + dt * rates.densityRate[i], floor);
    }

    std::vector<Vector<Dim>> x0_, v0_;
    std::vector<double> rho0_;
};

} // namespace marea
