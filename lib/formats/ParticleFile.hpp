#pragma once
// constant/particles.h5, the particle "mesh" genParticles writes and the solver starts from.
// Layout (format "marea-particles-1"): datasets position and normal (N x dimension), mass, h,
// kind (0 fluid, 1 wall), region, id (N); attributes dimension, dx, hdx, h, format,
// regionNames, regionKinds, domainMin, domainMax.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace marea {

struct ParticleFileData {
    int dimension = 2;
    double dx = 0, hdx = 0, h = 0;
    std::vector<double> position;     // N*dimension, row-major (x0 y0 x1 y1 ...)
    std::vector<double> normal;       // N*dimension, zero rows for fluid
    std::vector<double> mass;         // N
    std::vector<std::uint8_t> kind;   // N, 0 fluid 1 wall
    std::vector<std::int32_t> region; // N, index into regionNames
    std::vector<std::int64_t> id;     // N
    std::vector<std::string> regionNames;
    std::vector<std::uint8_t> regionKinds;
    std::vector<double> domainMin, domainMax; // dimension each
    std::vector<std::uint8_t> periodic;       // dimension: 1 for a periodic axis (the domain repeats)
    std::size_t size() const { return mass.size(); }
};

inline constexpr const char* particleFileFormat = "marea-particles-1";

// Writes <name>.tmp and renames it over <name>, so a reader never sees a half-written file.
// Arrays of inconsistent sizes are a programming error (std::logic_error); a file that cannot
// be written (no constant/ folder, no permission, disk full) is an InputError. Either way
// nothing is left behind.
void writeParticleFile(const std::filesystem::path& path, const ParticleFileData& data);

// A missing, damaged or inconsistent file is an InputError naming constant/particles.h5,
// the dataset at fault, and whether to run genParticles first or again.
ParticleFileData readParticleFile(const std::filesystem::path& path);

} // namespace marea
