#pragma once
// The evolving fields saved at the start of a step, which the integrators advance from.
#include "particles/ParticleSet.hpp"
#include "sph/PairModel.hpp"

#include <algorithm>
#include <vector>

namespace marea {

template <int Dim>
struct StepState {
    std::vector<Vector<Dim>> position, velocity;
    std::vector<double> density, temperature;

    void save(const ParticleSet<Dim>& p)
    {
        position.assign(p.position.begin(), p.position.end());
        velocity.assign(p.velocity.begin(), p.velocity.end());
        density.assign(p.density.begin(), p.density.end());
        temperature.assign(p.temperature.begin(), p.temperature.end());
    }

    // Puts the saved fields back (the last good state, when a step failed).
    void restore(ParticleSet<Dim>& p) const
    {
        std::copy(position.begin(), position.end(), p.position.begin());
        std::copy(velocity.begin(), velocity.end(), p.velocity.begin());
        std::copy(density.begin(), density.end(), p.density.begin());
        std::copy(temperature.begin(), temperature.end(), p.temperature.begin());
    }
};

// Wall particles do not move; their density (when it follows continuity) never falls below
// rho0, so a wall never pulls fluid into it.
template <int Dim>
void advanceWallDensity(ParticleSet<Dim>& p, const StepState<Dim>& from, double dt, const RateFields<Dim>& rates,
                        double floor)
{
    for (std::size_t i = p.fluidCount; i < p.size(); ++i)
        p.density[i] = std::max(from.density[i] + dt * rates.densityRate[i], floor);
}

} // namespace marea
