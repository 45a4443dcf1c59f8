#pragma once
// Conversions between the solver's particle store and the file formats: the particle
// "mesh" (constant/particles.h5), the restart state (<time>/state.h5) and the VTK output.
#include "io/ParticleFile.hpp"
#include "io/StateFile.hpp"
#include "io/VtpWriter.hpp"
#include "particles/ParticleSet.hpp"

namespace marea {

template <int Dim>
ParticleSet<Dim> particleSetFromFile(const ParticleFileData& file);

template <int Dim>
ParticleSet<Dim> particleSetFromState(const StateFileData& state);

template <int Dim>
StateFileData stateOf(const ParticleSet<Dim>& p, double time, double deltaT, long long step);

// The fluid (fluid = true) or the wall particles as VTK point data: velocity (3 components),
// pressure, density, mass, id, and temperature when the case has one.
template <int Dim>
VtpContent vtpOf(const ParticleSet<Dim>& p, bool fluid);

} // namespace marea
