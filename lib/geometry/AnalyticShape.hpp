#pragma once
// Exact inside tests for the built-in shapes. They are the fast path of the lattice fill:
// a million gmsh isInside calls take tens of seconds, these take milliseconds.
#include "case/ParticleDict.hpp"
#include "geometry/Point.hpp"

#include <array>
#include <vector>

namespace marea {

// Even-odd (crossing number) test of (x, y) against closed polygons given as edges; the
// edges may come from several loops (holes included) in any order and orientation.
struct Edge2 {
    double x0, y0, x1, y1;
};
bool insideEdges(const std::vector<Edge2>& edges, double x, double y);

class AnalyticShape {
public:
    // region.shape must be box, circle, sphere or polygon.
    AnalyticShape(const RegionSettings& region, int dimension);

    Bounds bounds() const { return bounds_; }
    // Strictly inside; a point on the boundary is outside.
    bool contains(const Point& p) const;

private:
    RegionShape shape_;
    int dimension_;
    Bounds bounds_;
    Point centre_{0, 0, 0};
    double radius_ = 0.0;
    std::vector<Edge2> edges_; // polygon
};

} // namespace marea
