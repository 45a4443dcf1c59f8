#pragma once
// Generation works in 3-D coordinates for both dimensions (z = 0 in 2-D), as gmsh does;
// the particle file keeps only the first `dimension` components.
#include <array>
#include <cmath>

namespace marea {

using Point = std::array<double, 3>;

inline Point operator+(const Point& a, const Point& b)
{
    return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
inline Point operator-(const Point& a, const Point& b)
{
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline Point operator*(double s, const Point& a)
{
    return {s * a[0], s * a[1], s * a[2]};
}
inline double dot(const Point& a, const Point& b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline double norm(const Point& a)
{
    return std::sqrt(dot(a, a));
}

// Axis-aligned bounds of a set of points or of a shape.
struct Bounds {
    Point min{0, 0, 0};
    Point max{0, 0, 0};
};

} // namespace marea
