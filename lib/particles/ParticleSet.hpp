#pragma once
// The particle store: structure of arrays, fluid particles first [0, fluidCount), wall
// particles after them. Ids are stable labels for output; array order may change.
#include "core/ParticleKind.hpp"
#include "core/Vector.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace marea {

template <int Dim> struct ParticleSet {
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
};

} // namespace marea
