#pragma once
// wallPenetration: how far fluid has gone into the walls. For each fluid particle, its nearest
// wall particle b of the selected walls within 2 dx gives the depth behind the wall surface
//   depth = d_b - (x - x_b) . n_b,
// n_b the wall particle's unit normal into the fluid and d_b how far it lies behind the surface
// along n_b: for lattice walls (genParticles' rows) the distance mDBC mirrors about
// (sph/walls/WallSurfaceDistance.hpp: (k - 1/2) dx for row k of a box side), for walls placed on
// the surface 0. Fluid resting on lattice walls has depth -dx/2, the centre of its cell; depth 0
// is the wall surface, dx/2 the first row of lattice walls, dx half a spacing beyond it.
// Keys: region (one wall region; default all walls). Columns: behindSurface (particles with
// depth > 0), beyondFirstRow (depth > dx/2 + d_first, d_first the first row's depth: dx/2 for
// lattice walls, 0 on the surface; the fluid that crossed a row of wall particles), maxDepth
// [m] (the largest depth; nan with no fluid within 2 dx of the walls) and deepestId (the id of
// that particle, to find it in ParaView).
#include "functionObjects/TabulatedFunctionObject.hpp"
#include "functionObjects/WallSelection.hpp"

#include <cstdint>
#include <string>
#include <unordered_map>

namespace marea {

template <int Dim>
class WallPenetration : public TabulatedFunctionObject<Dim> {
public:
    static constexpr const char* typeName = "wallPenetration";

    WallPenetration(const FunctionObjectSettings& settings, const FunctionObjectCase& on);

private:
    void sample(const ParticleSet<Dim>& particles, std::vector<double>& values) override;
    // d_b of every wall particle, by id: measured at the first sample (the walls move rigidly, so
    // it does not change), again when a wall id is new.
    double surfaceDistanceOf(const ParticleSet<Dim>& particles, std::size_t w);

    WallSelection walls_;
    std::string kernel_;
    std::unordered_map<std::int64_t, double> surfaceDistance_;
};

} // namespace marea
