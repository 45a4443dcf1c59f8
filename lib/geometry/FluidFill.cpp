#include "geometry/FluidFill.hpp"

#include "geometry/PointMerger.hpp"

#include <gmsh.h>

#include <cmath>

namespace marea {

std::vector<Point> latticeFill(const Bounds& bounds, double dx, int dimension,
                               const std::function<bool(const Point&)>& inside)
{
    std::size_t count[3] = {1, 1, 1};
    for (int d = 0; d < dimension; ++d) {
        const auto i = static_cast<std::size_t>(d);
        // Whole cells only: each particle stands for a dx cell, and a cell that sticks out
        // of the bounds would put its particle closer than dx/2 to a wall there. The
        // tolerance keeps a side that is a whole number of dx (1 / 0.1) whole.
        count[i] = static_cast<std::size_t>(std::max(0.0, std::floor((bounds.max[i] - bounds.min[i]) / dx + 1e-9)));
    }
    std::vector<Point> points;
    for (std::size_t k = 0; k < count[2]; ++k)
        for (std::size_t j = 0; j < count[1]; ++j)
            for (std::size_t i = 0; i < count[0]; ++i) {
                const Point p{bounds.min[0] + (static_cast<double>(i) + 0.5) * dx,
                              bounds.min[1] + (static_cast<double>(j) + 0.5) * dx,
                              dimension == 3 ? bounds.min[2] + (static_cast<double>(k) + 0.5) * dx : 0.0};
                if (inside(p)) points.push_back(p);
            }
    return points;
}

std::vector<Point> meshNodeFill(int dimension, const std::vector<int>& tags, double dx)
{
    gmsh::option::setNumber("Mesh.MeshSizeMin", dx);
    gmsh::option::setNumber("Mesh.MeshSizeMax", dx);
    gmsh::model::mesh::generate(dimension);
    PointMerger merger(1e-6 * dx);
    for (const int tag : tags) {
        std::vector<std::size_t> nodeTags;
        std::vector<double> xyz, parametric;
        gmsh::model::mesh::getNodes(nodeTags, xyz, parametric, dimension, tag, true, false);
        for (std::size_t n = 0; n < nodeTags.size(); ++n)
            merger.add({xyz[3 * n], xyz[3 * n + 1], xyz[3 * n + 2]}, {0, 0, 0});
    }
    return merger.positions();
}

} // namespace marea
