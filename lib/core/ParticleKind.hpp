#pragma once
// What a particle is, and the named region of particleDict it came from.
#include <cstdint>
#include <string>

namespace marea {

enum class ParticleKind : std::uint8_t { fluid = 0, wall = 1 };

struct Region {
    std::string name;
    ParticleKind kind = ParticleKind::fluid;
};

} // namespace marea
