// The three inside tests agree: the analytic one of the built-in shapes (the fast path),
// gmsh's isInside on OpenCASCADE surfaces (through parametric coordinates), and the
// boundary-polygon test used for the surfaces of .geo files.
#include "case/ParticleDict.hpp"
#include "geometry/AnalyticShape.hpp"
#include "geometry/GmshInside.hpp"
#include "geometry/GmshModel.hpp"
#include "geometry/GmshSession.hpp"
#include "geometry/SurfaceOutline.hpp"

#include <gtest/gtest.h>

#include <gmsh.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

namespace {

using marea::Point;

marea::RegionSettings region(const std::string& yaml)
{
    const marea::ParticleSettings s = marea::parseParticleDict(
        marea::Dictionary::fromString("dx: 0.1\nregions:\n  r: " + yaml + "\n", "system/particleDict"),
        std::filesystem::temp_directory_path());
    return s.regions.front();
}

double distanceToSegment(const Point& p, double ax, double ay, double bx, double by)
{
    const double vx = bx - ax, vy = by - ay;
    const double t = std::clamp(((p[0] - ax) * vx + (p[1] - ay) * vy) / (vx * vx + vy * vy), 0.0, 1.0);
    return std::hypot(p[0] - ax - t * vx, p[1] - ay - t * vy);
}

// Distance of p to the shape's boundary, to leave out points where rounding may decide.
double boundaryDistance(const marea::RegionSettings& r, const Point& p)
{
    if (r.shape == marea::RegionShape::circle)
        return std::fabs(std::hypot(p[0] - r.centre[0], p[1] - r.centre[1]) - r.radius);
    std::vector<std::array<double, 2>> corners = r.points;
    if (r.shape == marea::RegionShape::box)
        corners = {{r.min[0], r.min[1]}, {r.max[0], r.min[1]}, {r.max[0], r.max[1]}, {r.min[0], r.max[1]}};
    double d = 1e300;
    for (std::size_t i = 0; i < corners.size(); ++i) {
        const auto& a = corners[i];
        const auto& b = corners[(i + 1) % corners.size()];
        d = std::min(d, distanceToSegment(p, a[0], a[1], b[0], b[1]));
    }
    return d;
}

class InsideTests : public ::testing::TestWithParam<std::string> {};

} // namespace

TEST_P(InsideTests, AnalyticGmshAndOutlineAgree)
{
    const marea::GmshSession session;
    gmsh::model::add("inside");
    const marea::RegionSettings r = region(GetParam());
    const marea::AnalyticShape analytic(r, 2);
    const int surface = marea::addBuiltInShape(r, 2).front();
    const marea::SurfaceOutline outline({surface}, 0.1 / 16.0);

    const marea::Bounds b = analytic.bounds();
    std::mt19937 random(12345);
    std::uniform_real_distribution<double> x(b.min[0] - 0.5, b.max[0] + 0.5), y(b.min[1] - 0.5, b.max[1] + 0.5);
    int inside = 0, compared = 0;
    for (int i = 0; i < 3000; ++i) {
        const Point p{x(random), y(random), 0.0};
        if (boundaryDistance(r, p) < 1e-4) continue;
        const bool exact = analytic.contains(p);
        ASSERT_EQ(marea::gmshSurfaceContains(surface, p), exact) << p[0] << " " << p[1];
        ASSERT_EQ(outline.contains(p), exact) << p[0] << " " << p[1];
        inside += exact;
        ++compared;
    }
    EXPECT_GT(inside, 100);
    EXPECT_LT(inside, compared - 100);
    // The outline's bounds are the shape's.
    for (std::size_t d = 0; d < 2; ++d) {
        EXPECT_NEAR(outline.bounds().min[d], b.min[d], 1e-5); // chords of curved sides
        EXPECT_NEAR(outline.bounds().max[d], b.max[d], 1e-5);
    }
    gmsh::model::remove();
}

INSTANTIATE_TEST_SUITE_P(
    BuiltInShapes, InsideTests,
    ::testing::Values("{ type: fluid, shape: box, min: (0.2 -1), max: (1.3 2) }",
                      "{ type: fluid, shape: circle, centre: (5 0.5), radius: 0.7 }",
                      "{ type: fluid, shape: polygon, points: [(10 0), (12 0), (10 2)] }",
                      "{ type: fluid, shape: polygon, points: [(0 0), (2 0), (2 2), (1 0.5), (0 2)] }"));

// Surfaces of the built-in .geo kernel, where gmsh 4.8's isInside cannot be trusted: the
// outline still counts the area right, holes included.
TEST(SurfaceOutline, GeoKernelSurfaceWithHole)
{
    const std::filesystem::path file = std::filesystem::temp_directory_path() / "marea-test-outline.geo";
    std::ofstream(file) << R"(
Point(1) = {0, 0, 0}; Point(2) = {4, 0, 0}; Point(3) = {4, 3, 0}; Point(4) = {0, 3, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Point(5) = {2, 1.5, 0}; Point(6) = {3, 1.5, 0}; Point(7) = {1, 1.5, 0};
Circle(5) = {6, 5, 7}; Circle(6) = {7, 5, 6};
Curve Loop(1) = {1, 2, 3, 4}; Curve Loop(2) = {5, 6};
Plane Surface(1) = {1, 2};
)";
    const marea::GmshSession session;
    gmsh::open(file.string());
    const marea::SurfaceOutline outline({1}, 0.01);
    const double step = 0.01;
    std::size_t inside = 0;
    for (int i = 0; i < 400; ++i)
        for (int j = 0; j < 300; ++j) inside += outline.contains({(i + 0.5) * step, (j + 0.5) * step, 0.0});
    const double area = 12.0 - M_PI;
    EXPECT_NEAR(static_cast<double>(inside) * step * step, area, 0.002 * area);
    EXPECT_FALSE(outline.contains({2.0, 1.5, 0.0}));
    EXPECT_TRUE(outline.contains({0.5, 0.5, 0.0}));
}
