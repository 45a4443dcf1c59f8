// The generalised wall (sph/walls/GeneralisedWalls.hpp): the velocity its particles show the
// viscous terms, no slip (the fluid's mirrored about the wall's) or slip (only the normal part
// mirrored), and what that does to a fluid sliding along it: no shear from a slip wall, the drag
// of a no-slip one; the wall pressure does not depend on the choice.
#include "PairLoopTesting.hpp"
#include "ParticleSets.hpp"
#include "neighbours/CellList.hpp"
#include "sph/EquationOfState.hpp"
#include "sph/KernelRegistry.hpp"
#include "sph/walls/GeneralisedWalls.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace marea;

namespace {

constexpr double dx = 0.01;
constexpr int columns = 16;  // periodic along x: every column alike
constexpr int fluidRows = 8; // fluid at y = (b + 1/2) dx above the wall surface y = 0
constexpr int wallRows = 3;  // lattice wall rows at y = -(k - 1/2) dx, normals (0 1)

// Fluid at velocity u over a lattice wall moving at w, pressure hydrostatic-free (uniform p0).
ParticleSet<2> fluidOverWall(const Vector<2>& u, const Vector<2>& w, double p0)
{
    ParticleSet<2> p = particleSets::WallStrip{dx, columns, fluidRows, wallRows}.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.velocity[i] = p.isFluid(i) ? u : w;
        p.pressure[i] = p0;
    }
    return p;
}

CellList<2> cellsOf(const ParticleSet<2>& p)
{
    return particleSets::WallStrip{dx, columns, fluidRows, wallRows}.cells(p);
}

// The wall fields after the wall model's update (pressures written into p).
WallFields<2> updated(ParticleSet<2>& p, const CellList<2>& cells, const GeneralisedWalls& model)
{
    WallFields<2> walls;
    walls.viscousVelocity.assign(p.size(), Vector<2>::Zero());
    walls.conducts.assign(p.size(), 0);
    walls.conductionTemperature.assign(p.size(), 0.0);
    const TaitEquation eos{1000.0, 20.0, 7.0, 0.0};
    model.beforeRates(p, cells, CubicSpline<2>(p.h), eos, Vector<2>(Vector<2>::Zero()), 0.0, walls);
    return walls;
}

GeneralisedWalls withSlip(bool slip)
{
    GeneralisedWalls w;
    w.slip = slip;
    return w;
}

} // namespace

TEST(GeneralisedWalls, NoSlipMirrorsTheFluidVelocityAboutTheWalls)
{
    const Vector<2> u(1.0, -0.2), w(0.5, 0.0);
    auto p = fluidOverWall(u, w, 100.0);
    const auto cells = cellsOf(p);
    const auto walls = updated(p, cells, withSlip(false));
    // Rows 1 and 2 see the uniform fluid; row 3 (3 dx deep, beyond 2h = 2.67 dx) sees none and
    // keeps its own velocity.
    for (int a = 0; a < columns; ++a) {
        const std::size_t first = p.fluidCount + static_cast<std::size_t>(a * wallRows);
        for (int k = 0; k < 2; ++k) {
            EXPECT_NEAR(walls.viscousVelocity[first + k].x(), 2 * w.x() - u.x(), 1e-12);
            EXPECT_NEAR(walls.viscousVelocity[first + k].y(), 2 * w.y() - u.y(), 1e-12);
        }
        EXPECT_EQ(walls.viscousVelocity[first + 2], w);
    }
}

TEST(GeneralisedWalls, SlipKeepsTheTangentialVelocityAndMirrorsTheNormalOne)
{
    const Vector<2> u(1.0, -0.2), w(0.5, 0.0);
    auto p = fluidOverWall(u, w, 100.0);
    const auto cells = cellsOf(p);
    const auto walls = updated(p, cells, withSlip(true));
    for (int a = 0; a < columns; ++a) {
        const std::size_t first = p.fluidCount + static_cast<std::size_t>(a * wallRows);
        for (int k = 0; k < 2; ++k) {
            EXPECT_NEAR(walls.viscousVelocity[first + k].x(), u.x(), 1e-12); // the fluid's, not the wall's
            EXPECT_NEAR(walls.viscousVelocity[first + k].y(), -u.y(), 1e-12);
        }
    }
}

TEST(GeneralisedWalls, SlipMirrorOnAnObliqueWallIn3D)
{
    const GeneralisedWalls slip = withSlip(true);
    const Vector<3> n = Vector<3>(1.0, 2.0, 2.0) / 3.0; // a unit normal
    const Vector<3> fluid(0.3, -1.0, 0.7), wall(0.1, 0.2, -0.4);
    const Vector<3> seen = slip.viscousVelocity<3>(fluid, wall, n);
    // Relative to the fluid only the normal part is left, and it is twice the fluid's approach.
    const Vector<3> relative = fluid - seen;
    EXPECT_NEAR((relative - relative.dot(n) * n).norm(), 0.0, 1e-15);
    EXPECT_NEAR(relative.dot(n), 2.0 * (fluid - wall).dot(n), 1e-15);
    // Relative to the wall, its normal part is the fluid's mirrored: (seen - w).n = -(u - w).n.
    EXPECT_NEAR((seen - wall).dot(n), -(fluid - wall).dot(n), 1e-15);
}

TEST(GeneralisedWalls, PressureDoesNotDependOnTheSlipCondition)
{
    auto noSlip = fluidOverWall(Vector<2>(1.0, -0.2), Vector<2>::Zero(), 250.0);
    auto slip = noSlip;
    const auto cells = cellsOf(noSlip);
    updated(noSlip, cells, withSlip(false));
    updated(slip, cells, withSlip(true));
    for (std::size_t w = noSlip.fluidCount; w < noSlip.size(); ++w) {
        EXPECT_EQ(noSlip.pressure[w], slip.pressure[w]);
        EXPECT_EQ(noSlip.density[w], slip.density[w]);
    }
    EXPECT_NEAR(noSlip.pressure[noSlip.fluidCount], 250.0, 1e-9); // no gravity: the fluid's pressure
}

TEST(GeneralisedWalls, ASlipWallExertsNoShearOnASlidingFluid)
{
    // Fluid sliding at 1 m/s along a wall at rest: Morris's viscous term drags the rows next to a
    // no-slip wall back and leaves them alone next to a slip wall (the fluid is uniform, so the
    // only shear is the wall's).
    const Vector<2> u(1.0, 0.0);
    for (const bool slip : {false, true}) {
        auto p = fluidOverWall(u, Vector<2>::Zero(), 0.0);
        const auto cells = cellsOf(p);
        const auto walls = updated(p, cells, withSlip(slip));
        PairSetup<2> model = pairLoopTesting::pairTermsOnly<2>(p.h);
        model.wallContinuity = false;
        const auto rates = pairLoopTesting::ratesOf<MorrisViscosity>(p, cells, CubicSpline<2>(p.h), model, walls);
        for (int a = 0; a < columns; ++a) {
            const std::size_t nextToWall = static_cast<std::size_t>(a * fluidRows);
            const double drag = rates.acceleration[nextToWall].x();
            if (slip)
                EXPECT_NEAR(drag, 0.0, 1e-12) << "column " << a;
            else // of the order of nu (2 u) / dx^2 = 0.02 m/s^2, the mirror's velocity jump over a spacing
                EXPECT_TRUE(drag < -0.005 && drag > -0.05) << "column " << a << ": " << drag;
        }
    }
}
