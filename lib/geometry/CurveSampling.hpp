#pragma once
// Points along gmsh curves: a dense polyline that follows the curve, and the same polyline
// resampled at a fixed arc-length spacing, as wall particles need.
#include "geometry/Point.hpp"

#include <vector>

namespace marea {

// Points of curve `tag` of the current gmsh model, consecutive ones at most about `spacing`
// apart, both ends included.
std::vector<Point> curvePolyline(int tag, double spacing);

struct ArcSamples {
    std::vector<Point> position;
    std::vector<Point> tangent; // unit, along the polyline's direction
};

// round(length / spacing) equal arcs (at least one), so both ends are samples and the
// spacing differs from the asked one by at most half a spacing over the whole curve.
ArcSamples resampleByArcLength(const std::vector<Point>& polyline, double spacing);

} // namespace marea
