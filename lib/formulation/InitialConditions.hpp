#pragma once
// Applies 0/U, 0/p and 0/T to the particles: the fluid takes internalField, any region
// listed under `regions` (fluid or wall) takes its own value. Pressure becomes density
// through the equation of state (the hydrostatic start is the corrected eq. 38 of the paper).
#include "case/InitialFields.hpp"
#include "formulation/EquationOfStateChoice.hpp"
#include "particles/ParticleSet.hpp"

#include <map>
#include <optional>

namespace marea {

struct InitialFieldSet {
    std::optional<FieldSpec> U, p, T;
};

template <int Dim>
void applyInitialFields(ParticleSet<Dim>& particles, const InitialFieldSet& fields, const AnyEquationOfState& eos,
                        const Vector<Dim>& gravity);

} // namespace marea
