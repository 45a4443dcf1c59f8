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
    // The edges of one surface, sorted into horizontal bands so that a point is tested
    // against the few edges its band crosses, not against the whole outline.
    struct Bands {
        double y0 = 0, height = 1;
        std::vector<std::vector<Edge2>> edges;
        std::size_t index(double y) const;
    };
    static Bands band(const std::vector<Edge2>& edges);
    std::vector<Bands> surfaces_;
    Bounds bounds_;
};

} // namespace marea
