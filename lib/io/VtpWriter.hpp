#pragma once
// One particle set as a VTK XML PolyData file (.vtp) for ParaView: binary appended data,
// zlib-compressed, one vertex cell per particle so the points render without a glyph filter.
// The content is plain arrays, so this knows nothing of Dim or of the particle store: a 2D
// set is written as 3-D points with z = 0.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace marea {

struct PointField {
    std::string name;
    int components = 1;
    std::vector<double> values; // N * components, point after point
    // A vector in the space of the points (velocity, normal): written with 3 components,
    // padded with zeros in 2D, because ParaView only treats 3-component arrays as vectors.
    bool isVector = false;
};

struct PointIdField {
    std::string name;
    std::vector<std::int64_t> values; // N
};

struct VtpContent {
    int dimension = 2;             // 1, 2 or 3
    std::vector<double> positions; // N * dimension
    std::vector<PointField> fields;
    std::vector<PointIdField> idFields;

    std::size_t size() const
    {
        return dimension > 0 ? positions.size() / static_cast<std::size_t>(dimension) : 0;
    }
};

struct VtpOptions {
    // zlib level 1..9. Particle data compresses little better at 9 than at 1 and takes
    // several times longer (see the benchmarkOutput utility), so the default is fast.
    int compressionLevel = 1;
};

// Throws std::invalid_argument when the content is inconsistent (a field of the wrong size:
// a bug in the caller) and std::runtime_error naming the file and the reason when the file
// cannot be written (missing or read-only folder, disk full).
void writeVtp(const std::filesystem::path &file, const VtpContent &content,
              const VtpOptions &options = {});

} // namespace marea
