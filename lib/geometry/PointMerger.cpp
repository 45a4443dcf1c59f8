#include "geometry/PointMerger.hpp"

namespace marea {

PointMerger::PointMerger(double tolerance) : tolerance_(tolerance), cellSize_(4.0 * tolerance) {}

std::size_t PointMerger::CellHash::operator()(const Cell& c) const
{
    const auto mix = [](std::uint64_t h, std::int64_t v) {
        return (h ^ static_cast<std::uint64_t>(v)) * 0x100000001b3ULL;
    };
    return static_cast<std::size_t>(mix(mix(mix(0xcbf29ce484222325ULL, c.i), c.j), c.k));
}

PointMerger::Cell PointMerger::cellOf(const Point& p) const
{
    return {static_cast<std::int64_t>(std::floor(p[0] / cellSize_)),
            static_cast<std::int64_t>(std::floor(p[1] / cellSize_)),
            static_cast<std::int64_t>(std::floor(p[2] / cellSize_))};
}

void PointMerger::add(const Point& position, const Point& normal)
{
    const Cell home = cellOf(position);
    // A point within the tolerance may sit across a cell face: look at the neighbours too.
    for (std::int64_t di = -1; di <= 1; ++di)
        for (std::int64_t dj = -1; dj <= 1; ++dj)
            for (std::int64_t dk = -1; dk <= 1; ++dk) {
                const auto it = cells_.find({home.i + di, home.j + dj, home.k + dk});
                if (it == cells_.end()) continue;
                for (const std::size_t index : it->second)
                    if (norm(positions_[index] - position) <= tolerance_) {
                        normalSums_[index] = normalSums_[index] + normal;
                        return;
                    }
            }
    cells_[home].push_back(positions_.size());
    positions_.push_back(position);
    normalSums_.push_back(normal);
}

std::vector<Point> PointMerger::normals() const
{
    std::vector<Point> out;
    out.reserve(normalSums_.size());
    for (const auto& n : normalSums_) {
        const double length = norm(n);
        out.push_back(length > 1e-12 ? (1.0 / length) * n : Point{0, 0, 0});
    }
    return out;
}

} // namespace marea
