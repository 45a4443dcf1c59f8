#include "geometry/SurfaceOutline.hpp"

#include "geometry/CurveSampling.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cstdlib>
#include <limits>

namespace marea {

SurfaceOutline::SurfaceOutline(const std::vector<int>& surfaceTags, double spacing)
{
    constexpr double inf = std::numeric_limits<double>::infinity();
    bounds_ = {{inf, inf, 0}, {-inf, -inf, 0}};
    for (const int surface : surfaceTags) {
        gmsh::vectorpair curves;
        gmsh::model::getBoundary({{2, surface}}, curves, false, false, false);
        std::vector<Edge2> edges;
        for (const auto& [dim, tag] : curves) {
            if (dim != 1) continue;
            const std::vector<Point> line = curvePolyline(std::abs(tag), spacing);
            for (std::size_t i = 1; i < line.size(); ++i)
                edges.push_back({line[i - 1][0], line[i - 1][1], line[i][0], line[i][1]});
            for (const auto& p : line)
                for (std::size_t d = 0; d < 2; ++d) {
                    bounds_.min[d] = std::min(bounds_.min[d], p[d]);
                    bounds_.max[d] = std::max(bounds_.max[d], p[d]);
                }
        }
        edges_.push_back(std::move(edges));
    }
}

bool SurfaceOutline::contains(const Point& p) const
{
    return std::any_of(edges_.begin(), edges_.end(),
                       [&](const std::vector<Edge2>& edges) { return insideEdges(edges, p[0], p[1]); });
}

} // namespace marea
