// Known answers of each function object on hand-made particle sets.
#include "FunctionObjectTesting.hpp"

#include "sph/kernels/CubicSpline.hpp"
#include "sph/kernels/WendlandC2.hpp"

#include <cmath>
#include <numbers>

using namespace marea;
using namespace marea::testing;

namespace {

using V2 = Vector<2>;

ParticleSet<2> damBreakLike()
{
    // A collapsing column: fluid along the floor, one splash ahead and high, one particle of
    // another fluid region further on, and a wall particle furthest of all (never counts).
    auto p = particlesAt<2>({V2(0.05, 0.05), V2(0.05, 0.9), V2(0.5, 0.05), V2(1.2, 0.1), V2(1.9, 0.8), V2(2.5, 0.05)},
                            {V2(3.0, 0.0)});
    p.region[5] = 2; // oil
    return p;
}

} // namespace

TEST(SurgeFront, MaxAlongDirectionOverAllFluid)
{
    const auto v = sampleOnce<2>("  front: { type: surgeFront }\n", damBreakLike());
    ASSERT_EQ(v.size(), 1u);
    EXPECT_DOUBLE_EQ(v[0], 2.5);
}

TEST(SurgeFront, RegionOriginAndMaxHeight)
{
    const auto v = sampleOnce<2>("  front: { type: surgeFront, region: water, origin: (0.05 0), maxHeight: 0.5 }\n"
                                 "  back:  { type: surgeFront, direction: (-2 0) }\n",
                                 damBreakLike());
    ASSERT_EQ(v.size(), 2u);
    EXPECT_DOUBLE_EQ(v[0], 1.2 - 0.05); // the splash at y 0.8 and the oil do not count
    EXPECT_DOUBLE_EQ(v[1], -0.05);      // normalised direction: the rear edge, x = 0.05
}

TEST(SurgeFront, NoParticleCountsGivesNaN)
{
    const auto v = sampleOnce<2>("  front: { type: surgeFront, maxHeight: -1 }\n", damBreakLike());
    ASSERT_EQ(v.size(), 1u);
    EXPECT_TRUE(std::isnan(v[0]));
}

TEST(SurgeFront, ThreeDimensions)
{
    using V3 = Vector<3>;
    auto p = particlesAt<3>({V3(0.1, 0.2, 0.0), V3(0.4, 0.9, 0.1), V3(0.3, 0.1, 2.0)});
    const auto v = sampleOnce<3>("  f: { type: surgeFront, direction: (0 1 0), maxHeight: 1 }\n", p);
    ASSERT_EQ(v.size(), 1u);
    EXPECT_DOUBLE_EQ(v[0], 0.9);
}

TEST(ColumnHeight, HighestFluidInBand)
{
    const auto v = sampleOnce<2>("  H:    { type: columnHeight, band: { max: (0.1 10) } }\n"
                                 "  all:  { type: columnHeight }\n"
                                 "  none: { type: columnHeight, band: { min: (5 0), max: (6 1) } }\n",
                                 damBreakLike());
    ASSERT_EQ(v.size(), 3u);
    EXPECT_DOUBLE_EQ(v[0], 0.9);
    EXPECT_DOUBLE_EQ(v[1], 0.9);
    EXPECT_TRUE(std::isnan(v[2]));
}

TEST(ColumnHeight, AxisIsNormalised)
{
    const auto v = sampleOnce<2>("  h: { type: columnHeight, axis: (0 -3), band: { min: (0.4 0), max: (2 1) } }\n",
                                 damBreakLike());
    ASSERT_EQ(v.size(), 1u);
    EXPECT_DOUBLE_EQ(v[0], -0.05); // lowest fluid in the band, as a height along -y
}

TEST(Ellipse, LatticeClippedToRotatedEllipse)
{
    const double a = 2.0, b = 0.5, angle = 30.0 * std::numbers::pi / 180.0;
    const double dx = 0.01;
    const V2 centre(0.3, -0.2);
    const V2 major(std::cos(angle), std::sin(angle));
    const V2 minor(-std::sin(angle), std::cos(angle));
    std::vector<V2> fluid;
    for (int i = -250; i <= 250; ++i)
        for (int j = -250; j <= 250; ++j) {
            const V2 r((i + 0.5) * dx, (j + 0.5) * dx);
            const double u = r.dot(major) / a, w = r.dot(minor) / b;
            if (u * u + w * w <= 1.0) fluid.push_back(centre + r);
        }
    auto p = particlesAt<2>(fluid);
    p.dx = dx;
    const auto v = sampleOnce<2>("  patch: { type: ellipse }\n", p);
    ASSERT_EQ(v.size(), 5u);
    EXPECT_NEAR(v[0], a, 0.01 * a);
    EXPECT_NEAR(v[1], b, 0.01 * b);
    EXPECT_NEAR(v[2], a, 0.01 * a);
    EXPECT_NEAR(v[3], b, 0.01 * b);
    EXPECT_NEAR(v[4], 30.0, 1.0);
}

TEST(Ellipse, CircleOfUnitRadiusHasEqualAxes)
{
    const double dx = 0.02;
    std::vector<V2> fluid;
    for (int i = -60; i <= 60; ++i)
        for (int j = -60; j <= 60; ++j) {
            const V2 r((i + 0.5) * dx, (j + 0.5) * dx);
            if (r.norm() <= 1.0) fluid.push_back(r);
        }
    auto p = particlesAt<2>(fluid);
    p.dx = dx;
    const auto v = sampleOnce<2>("  patch: { type: ellipse }\n", p);
    ASSERT_EQ(v.size(), 5u);
    EXPECT_NEAR(v[0], 1.0, 0.005);
    EXPECT_NEAR(v[1], 1.0, 0.005);
    EXPECT_NEAR(v[0] * v[1], 1.0, 0.01); // the seed's check: a b = R^2
}

TEST(FieldStatistics, ExactTotals)
{
    auto p = particlesAt<2>({V2(0, 0), V2(1, 0), V2(2, 0)}, {V2(5, 5)});
    p.mass = {1.0, 2.0, 0.5, 100.0};
    p.velocity = {V2(3, 4), V2(0, -1), V2(2, 0), V2(50, 0)};
    p.density = {999.0, 1001.5, 1000.0, 5000.0};
    p.pressure = {-10.0, 20.0, 0.0, 1e9};
    const auto v = sampleOnce<2>("  stats: { type: fieldStatistics }\n", p);
    ASSERT_EQ(v.size(), 8u);
    EXPECT_EQ(v[0], 3.5);                              // mass, walls excluded
    EXPECT_EQ(v[1], 0.5 * (1 * 25 + 2 * 1 + 0.5 * 4)); // kinetic energy 14.5
    EXPECT_EQ(v[2], 5.0);                              // max speed
    EXPECT_EQ(v[3], 999.0);
    EXPECT_EQ(v[4], 1001.5);
    EXPECT_EQ(v[5], -10.0);
    EXPECT_EQ(v[6], 20.0);
    EXPECT_EQ(v[7], 3.0);
}

TEST(FieldStatistics, OneRegion)
{
    auto p = particlesAt<2>({V2(0, 0), V2(1, 0), V2(2, 0)});
    p.region = {0, 2, 2};
    p.mass = {1.0, 2.0, 4.0};
    const auto v = sampleOnce<2>("  stats: { type: fieldStatistics, region: oil }\n", p);
    ASSERT_EQ(v.size(), 8u);
    EXPECT_EQ(v[0], 6.0);
    EXPECT_EQ(v[7], 2.0);
}

TEST(Probes, UniformFieldAtAParticle)
{
    std::vector<V2> fluid;
    for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 10; ++j) fluid.push_back(V2(0.1 * i, 0.1 * j));
    auto p = particlesAt<2>(fluid);
    p.pressure.assign(p.size(), 1234.5);
    p.density.assign(p.size(), 1002.25);
    p.velocity.assign(p.size(), V2(0.3, -0.7));
    p.temperature.assign(p.size(), 293.15);
    const auto v = sampleOnce<2>("  probe: { type: probes, points: [(0.5 0.5), (0.3 0.2), (20 "
                                 "20)], fields: [p, U, rho, T] }\n",
                                 p);
    ASSERT_EQ(v.size(), 3u * 5u);
    for (int k = 0; k < 2; ++k) {
        EXPECT_DOUBLE_EQ(v[5 * k + 0], 1234.5);
        EXPECT_DOUBLE_EQ(v[5 * k + 1], 0.3);
        EXPECT_DOUBLE_EQ(v[5 * k + 2], -0.7);
        EXPECT_DOUBLE_EQ(v[5 * k + 3], 1002.25);
        EXPECT_DOUBLE_EQ(v[5 * k + 4], 293.15);
    }
    for (int c = 10; c < 15; ++c) EXPECT_TRUE(std::isnan(v[c])) << c; // far from the fluid
}

TEST(Probes, ShepardOfALinearFieldBetweenTwoParticles)
{
    // Two particles, the probe halfway: equal weights, so the mean of the two values.
    auto p = particlesAt<2>({V2(0, 0), V2(0.1, 0)});
    p.pressure = {100.0, 300.0};
    const auto v = sampleOnce<2>("  probe: { type: probes, points: [(0.05 0)], fields: [p] }\n", p);
    ASSERT_EQ(v.size(), 1u);
    EXPECT_DOUBLE_EQ(v[0], 200.0);
}

TEST(Probes, NoTemperatureGivesNaN)
{
    auto p = particlesAt<2>({V2(0, 0)});
    const auto v = sampleOnce<2>("  probe: { type: probes, points: [(0 0)], fields: [T, p] }\n", p);
    ASSERT_EQ(v.size(), 2u);
    EXPECT_TRUE(std::isnan(v[0]));
    EXPECT_DOUBLE_EQ(v[1], 0.0);
}

TEST(Probes, InterpolateWithTheCaseKernel)
{
    // Three particles unevenly spaced about the probe: the Shepard mean depends on the
    // kernel's shape, so each kernel's value is the one its own weights give.
    auto p = particlesAt<2>({V2(0, 0), V2(0.1, 0), V2(0.22, 0)});
    p.pressure = {100.0, 300.0, 900.0};
    const V2 probe(0.04, 0.0);
    const auto expected = [&](const auto& kernel) {
        double sum = 0.0, weight = 0.0;
        for (std::size_t j = 0; j < p.size(); ++j) {
            const double w = kernel.value((p.position[j] - probe).norm());
            sum += w * p.pressure[j];
            weight += w;
        }
        return sum / weight;
    };
    const std::string entry = "  probe: { type: probes, points: [(0.04 0)], fields: [p] }\n";
    const double cubic = sampleOnce<2>(entry, p, "cubicSpline").at(0);
    const double wendland = sampleOnce<2>(entry, p, "wendlandC2").at(0);
    // The .dat file holds 10 significant digits.
    EXPECT_NEAR(cubic, expected(CubicSpline<2>(p.h)), 1e-9 * std::fabs(cubic));
    EXPECT_NEAR(wendland, expected(WendlandC2<2>(p.h)), 1e-9 * std::fabs(wendland));
    EXPECT_GT(std::fabs(cubic - wendland), 1.0) << "the two kernels should weigh these particles differently";
}
