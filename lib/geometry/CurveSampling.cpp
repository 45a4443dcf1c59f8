#include "geometry/CurveSampling.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>

namespace marea {

namespace {

std::vector<Point> curvePoints(int tag, double t0, double t1, std::size_t intervals)
{
    std::vector<double> parameters(intervals + 1);
    for (std::size_t i = 0; i <= intervals; ++i)
        parameters[i] = t0 + (t1 - t0) * static_cast<double>(i) / static_cast<double>(intervals);
    std::vector<double> xyz;
    gmsh::model::getValue(1, tag, parameters, xyz);
    std::vector<Point> points(intervals + 1);
    for (std::size_t i = 0; i <= intervals; ++i) points[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
    return points;
}

double polylineLength(const std::vector<Point>& points)
{
    double length = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i) length += norm(points[i] - points[i - 1]);
    return length;
}

} // namespace

std::vector<Point> curvePolyline(int tag, double spacing)
{
    std::vector<double> lo, hi;
    gmsh::model::getParametrizationBounds(1, tag, lo, hi);
    // A coarse pass estimates the length; the fine pass is uniform in the parameter, which
    // is close enough to uniform in length for lines, arcs and smooth splines.
    const double estimate = polylineLength(curvePoints(tag, lo[0], hi[0], 64));
    const double wanted = std::ceil(2.0 * estimate / spacing);
    const auto intervals = static_cast<std::size_t>(std::clamp(wanted, 64.0, 4e6));
    return curvePoints(tag, lo[0], hi[0], intervals);
}

ArcSamples resampleByArcLength(const std::vector<Point>& polyline, double spacing)
{
    ArcSamples out;
    if (polyline.size() < 2) return out;
    std::vector<double> s(polyline.size(), 0.0);
    for (std::size_t i = 1; i < polyline.size(); ++i) s[i] = s[i - 1] + norm(polyline[i] - polyline[i - 1]);
    const double length = s.back();
    if (length <= 0.0) return out;
    const auto arcs = static_cast<std::size_t>(std::max(1.0, std::round(length / spacing)));
    std::size_t segment = 1;
    for (std::size_t k = 0; k <= arcs; ++k) {
        const double target = length * static_cast<double>(k) / static_cast<double>(arcs);
        while (segment + 1 < polyline.size() && s[segment] < target) ++segment;
        const Point& a = polyline[segment - 1];
        const Point& b = polyline[segment];
        const double piece = s[segment] - s[segment - 1];
        const double f = piece > 0.0 ? std::clamp((target - s[segment - 1]) / piece, 0.0, 1.0) : 0.0;
        out.position.push_back(a + f * (b - a));
        out.tangent.push_back(piece > 0.0 ? (1.0 / piece) * (b - a) : Point{0, 0, 0});
    }
    out.position.back() = polyline.back(); // exactly the end point, so curves join cleanly
    return out;
}

} // namespace marea
