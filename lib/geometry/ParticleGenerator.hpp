#pragma once
// genParticles' work: the particles of every region of system/particleDict, in the layout
// of constant/particles.h5. Fluid particles come first (in region order), walls after;
// ids are 0..N-1 in that order.
#include "case/ParticleDict.hpp"
#include "formats/ParticleFile.hpp"

#include <filesystem>
#include <vector>

namespace marea {

using GeneratedParticles = ParticleFileData;

// rho0: density of the regions that give no rho, and of the walls.
GeneratedParticles generateParticles(const ParticleSettings& settings, double rho0);
// Reads rho0 from caseDir/constant/physicalProperties.
GeneratedParticles generateParticles(const ParticleSettings& settings, const std::filesystem::path& caseDir);

// Particles per region, indexed like regionNames.
std::vector<std::size_t> regionCounts(const ParticleFileData& particles);

} // namespace marea
