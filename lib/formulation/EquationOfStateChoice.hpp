#pragma once
// The equation of state of constant/physicalProperties: its model (Registries.hpp) reads its entries.
#include "case/PhysicalProperties.hpp"
#include "formulation/Registries.hpp"

namespace marea {

inline AnyEquationOfState makeEquationOfState(const PhysicalProperties& p)
{
    ModelContext c;
    c.rho0 = p.rho0;
    c.c0 = p.c0;
    return EquationsOfState::read(p.equationOfState, TaitEquation::name, c, "constant/physicalProperties");
}

} // namespace marea
