#pragma once
// wallPenetration: how far fluid has gone into the walls, as the depth of each fluid particle
// behind the wall surface (positive behind it, negative in front).
//  - lattice walls (genParticles' rows): each wall particle stands for its lattice cell, a cube
//    of side dx (sph/walls/WallSurfaceDistance.hpp), and the surface is where the cells end. A
//    particle inside a cell is as deep as the shortest way out of the cells along the lattice's
//    axes (the rays of surfaceDistance::distanceAlong, up to 3 dx less half a cell's diagonal);
//    one outside them at minus its distance to the nearest cell (fluid at rest on the walls: -dx/2).
//  - surface walls (the particles on the surface): -(x - x_b) . n_b of the nearest within 2 dx.
// The lattice's axes are taken as x, y, z: walls turned by a rotation of motionProperties are
// measured as if they were not turned. Keys: region (one wall region; default all walls).
// Columns: behindSurface (particles with depth > 0), beyondFirstRow (more than dx/2 beyond the
// walls' first row: depth > dx for lattice walls, whose first row is dx/2 behind the surface,
// dx/2 for surface walls), maxDepth [m] (the largest depth; nan with no fluid near a wall) and
// deepestId (the id of that particle, to find it in ParaView).
#include "functionObjects/TabulatedFunctionObject.hpp"
#include "functionObjects/WallSelection.hpp"

#include <cstdint>
#include <vector>

namespace marea {

template <int Dim>
class WallPenetration : public TabulatedFunctionObject<Dim> {
public:
    static constexpr const char* typeName = "wallPenetration";

    WallPenetration(const FunctionObjectSettings& settings, const FunctionObjectCase& on);

private:
    void sample(const ParticleSet<Dim>& particles, std::vector<double>& values) override;

    WallSelection walls_;
};

} // namespace marea
