#include "geometry/SurfaceOutline.hpp"

#include "geometry/CurveSampling.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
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
        surfaces_.push_back(band(edges));
    }
}

SurfaceOutline::Bands SurfaceOutline::band(const std::vector<Edge2>& edges)
{
    Bands bands;
    if (edges.empty()) return bands;
    double lo = edges.front().y0, hi = lo;
    for (const auto& e : edges) {
        lo = std::min({lo, e.y0, e.y1});
        hi = std::max({hi, e.y0, e.y1});
    }
    const auto count = static_cast<std::size_t>(std::clamp(std::sqrt(static_cast<double>(edges.size())), 1.0, 4096.0));
    bands.y0 = lo;
    bands.height = std::max(hi - lo, 1e-300) / static_cast<double>(count);
    bands.edges.resize(count);
    for (const auto& e : edges) {
        const std::size_t first = bands.index(std::min(e.y0, e.y1));
        const std::size_t last = bands.index(std::max(e.y0, e.y1));
        for (std::size_t b = first; b <= last; ++b) bands.edges[b].push_back(e);
    }
    return bands;
}

std::size_t SurfaceOutline::Bands::index(double y) const
{
    const double b = std::floor((y - y0) / height);
    return static_cast<std::size_t>(std::clamp(b, 0.0, static_cast<double>(edges.size() - 1)));
}

bool SurfaceOutline::contains(const Point& p) const
{
    return std::any_of(surfaces_.begin(), surfaces_.end(), [&](const Bands& bands) {
        return !bands.edges.empty() && insideEdges(bands.edges[bands.index(p[1])], p[0], p[1]);
    });
}

} // namespace marea
