#include "geometry/GmshInside.hpp"

#include <gmsh.h>

#include <vector>

namespace marea {

bool gmshSurfaceContains(int surfaceTag, const Point& p)
{
    // A plane's parametrization is x = o + u a + v b: three values give o, a and b.
    std::vector<double> xyz;
    gmsh::model::getValue(2, surfaceTag, {0, 0, 1, 0, 0, 1}, xyz);
    const double o[2] = {xyz[0], xyz[1]};
    const double a[2] = {xyz[3] - o[0], xyz[4] - o[1]};
    const double b[2] = {xyz[6] - o[0], xyz[7] - o[1]};
    const double det = a[0] * b[1] - a[1] * b[0];
    const double x = p[0] - o[0];
    const double y = p[1] - o[1];
    const double u = (x * b[1] - y * b[0]) / det;
    const double v = (a[0] * y - a[1] * x) / det;
    return gmsh::model::isInside(2, surfaceTag, {u, v}) > 0;
}

} // namespace marea
