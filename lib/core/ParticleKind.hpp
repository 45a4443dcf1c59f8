#pragma once
// What a particle is, and the named region of particleDict it came from.
#include <cstdint>
#include <string>

namespace marea {

enum class ParticleKind : std::uint8_t { fluid = 0, wall = 1 };

// How genParticles placed a region's particles (system/particleDict): a wall on its surface
// (the first row at dx/2 from it) or on the fluid's lattice; a fluid on the lattice or on the
// mesh nodes. unknown: a state written before the placement was kept.
enum class RegionPlacement : std::uint8_t { unknown = 0, surface, lattice, meshNodes };

struct Region {
    std::string name;
    ParticleKind kind = ParticleKind::fluid;
    RegionPlacement placement = RegionPlacement::unknown;
};

// The names particles.h5 and state.h5 store ("" for unknown), and back.
inline const char* placementName(RegionPlacement p)
{
    switch (p) {
    case RegionPlacement::surface: return "surface";
    case RegionPlacement::lattice: return "lattice";
    case RegionPlacement::meshNodes: return "meshNodes";
    case RegionPlacement::unknown: break;
    }
    return "";
}

inline RegionPlacement placementFromName(const std::string& name)
{
    for (const auto p : {RegionPlacement::surface, RegionPlacement::lattice, RegionPlacement::meshNodes})
        if (name == placementName(p)) return p;
    return RegionPlacement::unknown;
}

} // namespace marea
