// wallPenetration (functionObjects/WallPenetration.hpp): the depth behind the wall surface of
// fluid at rest on lattice walls (-dx/2), of droplets put behind the surface and beyond the
// first row of a tank's lattice walls and of surface walls, in 2-D and 3-D, and the region key.
#include "FunctionObjectTesting.hpp"
#include "HydrostaticTank.hpp"

#include <cmath>

using namespace marea;
using namespace marea::testing;

namespace {

using V2 = Vector<2>;
using V3 = Vector<3>;

const char* const entry = "  deep: { type: wallPenetration }\n";

TEST(WallPenetration, FluidAtRestOnLatticeWallsIsHalfASpacingInFront)
{
    const Water w;
    auto p = waterColumn<2>(w);
    addLatticeWall<2>(p, "tank", V2(0, 0), V2(w.L, 0.15), {true, true, true, false});
    const auto v = sampleOnce<2>(entry, p, onTank(p));
    ASSERT_EQ(v.size(), 4u);
    EXPECT_EQ(v[0], 0.0) << "none behind the surface";
    EXPECT_EQ(v[1], 0.0) << "none beyond the first row";
    EXPECT_NEAR(v[2], -0.5 * w.dx, 1e-12) << "the first fluid row's centre, dx/2 off the wall";
}

TEST(WallPenetration, DropletsBehindTheSurfaceAndBeyondTheFirstRow)
{
    const Water w;
    const double dx = w.dx;
    auto p = waterColumn<2>(w);
    const auto behind = static_cast<double>(p.fluidCount);
    addDroplet<2>(p, V2(-0.3 * dx, 10.5 * dx)); // between the surface (x = 0) and the first row (-dx/2)
    addDroplet<2>(p, V2(-1.2 * dx, 12.5 * dx)); // 0.3 dx in front of the second row (-1.5 dx)
    addLatticeWall<2>(p, "tank", V2(0, 0), V2(w.L, 0.15), {true, true, true, false});
    const auto v = sampleOnce<2>(entry, p, onTank(p));
    ASSERT_EQ(v.size(), 4u);
    EXPECT_EQ(v[0], 2.0) << "two behind the surface";
    EXPECT_EQ(v[1], 1.0) << "one more than dx/2 beyond the first row";
    EXPECT_NEAR(v[2], 1.2 * dx, 1e-12) << "the second droplet's depth: d = 1.5 dx less its 0.3 dx in front";
    EXPECT_EQ(v[3], behind + 1.0) << "its id";
}

TEST(WallPenetration, SurfaceWallsHaveTheirFirstRowOnTheSurface)
{
    const Water w;
    const double dx = w.dx;
    auto p = waterColumn<2>(w);
    addDroplet<2>(p, V2(-0.3 * dx, 10.5 * dx));     // behind the surface, within dx/2 of its row
    addDroplet<2>(p, V2(w.L + 0.7 * dx, 5.5 * dx)); // dx/2 and more beyond the right wall
    addSurfaceWall(p, "tank", V2(0, 0), V2(w.L, 0.15), {true, true, true, false});
    const auto v = sampleOnce<2>(entry, p, onTank(p));
    ASSERT_EQ(v.size(), 4u);
    EXPECT_EQ(v[0], 2.0);
    EXPECT_EQ(v[1], 1.0);
    EXPECT_NEAR(v[2], 0.7 * dx, 1e-12);
}

TEST(WallPenetration, ThreeDimensionsAndOneRegion)
{
    Water w;
    w.dx = 0.01;
    w.L = 0.1;
    w.H = 0.05;
    const double dx = w.dx;
    auto p = waterColumn<3>(w);
    addDroplet<3>(p, V3(4.5 * dx, 5.5 * dx, -1.1 * dx)); // through the floor, 0.4 dx short of its second row
    addLatticeWall<3>(p, "tank", V3(0, 0, 0), V3(w.L, w.L, 0.1), {true, true, true, true, false, false});
    addLatticeWall<3>(p, "floor", V3(0, 0, 0), V3(w.L, w.L, 0.1), {false, false, false, false, true, false});
    const auto all = sampleOnce<3>(entry, p, onTank(p));
    ASSERT_EQ(all.size(), 4u);
    EXPECT_EQ(all[0], 1.0);
    EXPECT_EQ(all[1], 1.0);
    EXPECT_NEAR(all[2], 1.1 * dx, 1e-12);
    const auto sides = sampleOnce<3>("  deep: { type: wallPenetration, region: tank }\n", p, onTank(p));
    ASSERT_EQ(sides.size(), 4u);
    EXPECT_EQ(sides[0], 0.0) << "the sides alone: the droplet went through the floor";
}

TEST(WallPenetration, TheShortestWayOutOfABoxOnTheFloor)
{
    // A box of lattice cells standing on the floor, [0.1, 0.12] x [0, 0.015] (4 x 3 cells): its
    // bottom row's normals point down into the floor, the floor's beneath it up into the box, as
    // genParticles makes them. A droplet 0.1 dx inside the box's right face, at its foot, is
    // 0.1 dx deep (the floor beneath is no way out), one 0.3 dx under its top and 1.5 dx from
    // its left face 0.3 dx deep.
    const double dx = 0.005;
    auto p = particlesAt<2>({V2(0.12 - 0.1 * dx, 0.6 * dx), V2(0.1 + 1.5 * dx, 0.015 - 0.3 * dx)});
    p.dx = dx;
    p.h = 1.333 * dx;
    addLatticeWall<2>(p, "floor", V2(0, 0), V2(0.2, 0.15), {false, false, true, false});
    std::vector<V2> x, n;
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 4; ++i) {
            x.push_back(V2(0.1 + (i + 0.5) * dx, (j + 0.5) * dx));
            n.push_back(j == 0 ? V2(0, -1) : i == 3 ? V2(1, 0) : i == 0 ? V2(-1, 0) : V2(0, 1));
        }
    addWall<2>(p, "box", RegionPlacement::lattice, x, n, p.mass.front());
    const auto v = sampleOnce<2>(entry, p, onTank(p));
    ASSERT_EQ(v.size(), 4u);
    EXPECT_EQ(v[0], 2.0);
    EXPECT_EQ(v[1], 0.0);
    EXPECT_NEAR(v[2], 0.3 * dx, 1e-12) << "the second droplet: up, not 1.5 dx to the left";
    EXPECT_EQ(v[3], 1.0) << "its id";
}

TEST(WallPenetration, TheRegionIsAWallRegion)
{
    const Water w;
    auto p = waterColumn<2>(w);
    addLatticeWall<2>(p, "tank", V2(0, 0), V2(w.L, 0.15), {true, true, true, false});
    TempCase tempCase;
    const auto e = errorOf([&] {
        makeFunctionObjects<2>(functionsOf("  deep: { type: wallPenetration, region: water }\n"), tempCase.path(), "0",
                               onTank(p));
    });
    EXPECT_EQ(e.key(), "functions.deep.region");
    EXPECT_NE(e.problem().find("'water' is a fluid region"), std::string::npos) << e.problem();
    EXPECT_NE(e.hint().find("tank"), std::string::npos) << e.hint();
}

} // namespace
