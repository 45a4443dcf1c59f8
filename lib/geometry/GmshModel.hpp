#pragma once
// The gmsh entities a region stands for: a built-in shape made with the OpenCASCADE kernel,
// or the entities of a physical group of the case's geometry file.
#include "case/ParticleDict.hpp"

#include <vector>

namespace marea {

// Adds the region's shape to the current gmsh model and returns the tags of its entities of
// the case dimension (one surface in 2-D, one volume in 3-D).
std::vector<int> addBuiltInShape(const RegionSettings& region, int dimension);

// Tags of the entities of dimension entityDim in the physical group region.group of the
// current model; an unknown name or a group of another dimension is an InputError.
std::vector<int> physicalGroupEntities(const ParticleSettings& settings, const RegionSettings& region, int entityDim);

} // namespace marea
