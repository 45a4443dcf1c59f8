#pragma once
// gmsh's own inside test for a planar surface. Debian's gmsh 4.8 isInside takes parametric
// coordinates, and getParametrization fails outside OpenCASCADE rectangles, so (u, v) comes
// from the affine map of the plane instead. Reliable for OpenCASCADE surfaces only (not for
// the built-in .geo kernel); kept to check SurfaceOutline and AnalyticShape against gmsh.
#include "geometry/Point.hpp"

namespace marea {

bool gmshSurfaceContains(int surfaceTag, const Point& p);

} // namespace marea
