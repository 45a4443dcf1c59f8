#pragma once
// The particle store: structure of arrays, the owned fluid first, then the owned walls (the
// ranges fluid() and walls(); with a domain decomposition, ghost ranges follow them). Loops
// name the range they need and ask isFluid(j) of a neighbour, never the index arithmetic. Ids are
// stable labels for output and for the neighbour order; array order may change.
#include "core/IndexRange.hpp"
#include "core/ParticleKind.hpp"
#include "core/Vector.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace marea {

// The ranges of a particle set as a small value, for the hot loops to hold in registers.
struct ParticleRanges {
    IndexRange fluid, walls;
    // Is neighbour j a fluid particle? (With ghosts: the owned or the ghost fluid.)
    bool isFluid(std::size_t j) const { return j < fluid.end; }
};

template <int Dim>
struct ParticleSet {
    std::vector<Vector<Dim>> position;
    std::vector<Vector<Dim>> velocity;
    std::vector<Vector<Dim>> normal; // unit wall normal into the fluid; zero for fluid
    std::vector<double> mass;
    std::vector<double> density;
    std::vector<double> pressure;
    std::vector<double> temperature;
    // v~ - v, the transport velocity's correction (sph/TransportVelocity.hpp); zero for walls,
    // empty when the formulation is off.
    std::vector<Vector<Dim>> transportCorrection;
    std::vector<std::int64_t> id;
    std::vector<std::int32_t> region; // index into regions
    std::vector<Region> regions;
    std::size_t fluidCount = 0;
    double dx = 0.0; // initial spacing
    double h = 0.0;  // smoothing length, uniform

    std::size_t size() const { return position.size(); }
    std::size_t wallCount() const { return size() - fluidCount; }
    bool isFluid(std::size_t i) const { return i < fluidCount; }
    IndexRange fluid() const { return {0, fluidCount}; }
    IndexRange walls() const { return {fluidCount, size()}; }
    IndexRange all() const { return {0, size()}; }
    ParticleRanges ranges() const { return {fluid(), walls()}; }
};

} // namespace marea
