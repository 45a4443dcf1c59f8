#pragma once
// The time integrators a case may name in system/sphSchemes' `integrator: { type }`. An integrator
// is a class template of lib/time with step(particles, dt, wallDensityFloor, rates, evaluate),
// permute(reordering) and restoreStart(particles); adding one means a line here and its name.
#include "case/Dictionary.hpp"
#include "time/PredictorCorrector.hpp"
#include "time/Symplectic.hpp"
#include "time/Verlet.hpp"

#include <fmt/format.h>

#include <optional>
#include <string>
#include <variant>

namespace marea {

template <int Dim>
using AnyIntegrator = std::variant<PredictorCorrector<Dim>, Symplectic<Dim>, Verlet<Dim>>;

struct IntegratorChoice {
    std::string type = "predictorCorrector";
    int verletCorrectEvery = 40; // DualSPHysics' VerletSteps

    std::string describe() const
    {
        if (type == "symplectic") return "symplectic position Verlet";
        if (type == "verlet") return fmt::format("Verlet with a corrective step every {} steps", verletCorrectEvery);
        return "predictor-corrector (Monaghan 1989)";
    }
    // Rate evaluations per step, for the benchmark's pair counts: the integrator's own (one, none
    // for Verlet) and the one Simulation::advance makes at the end of the step.
    int evaluationsPerStep() const { return type == "verlet" ? 1 : 2; }

    template <int Dim>
    AnyIntegrator<Dim> make() const
    {
        if (type == "symplectic") return Symplectic<Dim>{};
        if (type == "verlet") return Verlet<Dim>{verletCorrectEvery};
        return PredictorCorrector<Dim>{};
    }
};

// The `integrator` sub-dictionary of system/sphSchemes (the default without it).
inline IntegratorChoice readIntegratorChoice(const Dictionary& sphSchemes)
{
    IntegratorChoice c;
    const auto d = sphSchemes.optionalSubDict("integrator");
    if (!d) return c;
    c.type = d->getChoice("type", {"predictorCorrector", "symplectic", "verlet"});
    d->allowOnly(c.type == "verlet" ? std::vector<std::string>{"type", "correctEvery"}
                                    : std::vector<std::string>{"type"});
    c.verletCorrectEvery = d->getInteger("correctEvery", 40, {1.0, 1e9});
    return c;
}

} // namespace marea
