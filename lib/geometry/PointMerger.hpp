#pragma once
// Collects wall points and merges those that coincide (a corner shared by two sides, the
// end of one curve and the start of the next), summing their normals: a corner particle
// gets the normalised sum of both sides' normals and exists once.
#include "geometry/Point.hpp"

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace marea {

class PointMerger {
public:
    explicit PointMerger(double tolerance);

    void add(const Point& position, const Point& normal);
    const std::vector<Point>& positions() const { return positions_; }
    // Unit normals; a normal that sums to zero (two opposite sides meeting) stays zero.
    std::vector<Point> normals() const;

private:
    struct Cell {
        std::int64_t i, j, k;
        bool operator==(const Cell&) const = default;
    };
    struct CellHash {
        std::size_t operator()(const Cell& c) const;
    };
    Cell cellOf(const Point& p) const;

    double tolerance_;
    double cellSize_;
    std::vector<Point> positions_;
    std::vector<Point> normalSums_;
    std::unordered_map<Cell, std::vector<std::size_t>, CellHash> cells_;
};

} // namespace marea
