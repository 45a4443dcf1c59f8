#pragma once
// The equation of state of constant/physicalProperties.
#include "case/PhysicalProperties.hpp"
#include "sph/EquationOfState.hpp"

namespace marea {

inline AnyEquationOfState makeEquationOfState(const PhysicalProperties& p)
{
    if (p.eos == EquationOfStateType::linear) return LinearEquation{p.rho0, p.c0, p.backgroundPressure};
    return TaitEquation{p.rho0, p.c0, p.gamma, p.backgroundPressure};
}

} // namespace marea
