#pragma once
// Inside test for planar gmsh surfaces, from their boundary curves turned into a fine
// polygon. gmsh 4.8's own isInside is wrong for surfaces of its built-in (.geo) kernel and
// costs ~15 us a point for OpenCASCADE ones; this works for both and is fast.
#include "geometry/AnalyticShape.hpp"
#include "geometry/Point.hpp"

#include <vector>

namespace marea {

class SurfaceOutline {
public:
    // surfaceTags: surfaces of the current gmsh model, in the z = 0 plane.
    // spacing: longest edge of the polygon; the chord error on curved edges is spacing^2/(8R).
    SurfaceOutline(const std::vector<int>& surfaceTags, double spacing);

    Bounds bounds() const { return bounds_; }
    bool contains(const Point& p) const;

private:
    std::vector<std::vector<Edge2>> edges_; // one edge set per surface
    Bounds bounds_;
};

} // namespace marea
