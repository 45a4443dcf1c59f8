// wallPressure and wallForce on hand-made water at rest in a tank: the pressure on the floor,
// just above it and in a corner, the hydrostatic correction, dry points, the force on the floor
// and on a side wall for lattice and surface walls, in 2-D and 3-D, and the layouts refused.
#include "FunctionObjectTesting.hpp"
#include "HydrostaticTank.hpp"

#include <cmath>

using namespace marea;
using namespace marea::testing;

namespace {

using V2 = Vector<2>;
using V3 = Vector<3>;

// Water H = 0.1 m deep and L = 0.2 m wide, dx = 5 mm, in a tank of lattice walls 0.15 m high:
// the floor, and the two side walls reaching down behind the floor's ends (they fill the
// corners), as three regions; or one region with all three sides.
ParticleSet<2> latticeTank(const Water& w, bool oneRegion)
{
    auto p = waterColumn<2>(w);
    if (oneRegion) {
        addLatticeWall<2>(p, "tank", V2(0, 0), V2(w.L, 0.15), {true, true, true, false});
        return p;
    }
    const double below = 3 * w.dx;
    addLatticeWall<2>(p, "floor", V2(0, 0), V2(w.L, 0.15), {false, false, true, false});
    addLatticeWall<2>(p, "left", V2(0, -below), V2(w.L, 0.15), {true, false, false, false});
    addLatticeWall<2>(p, "right", V2(0, -below), V2(w.L, 0.15), {false, true, false, false});
    return p;
}

double rhoGH(const Water& w)
{
    return w.rho0 * w.g * w.H;
}

} // namespace

// The floor, 0.6 dx above it (3 mm with dx = 5 mm) and the corner, each against the hydrostatic
// pressure at its height, within 1%.
TEST(WallPressure, HydrostaticOnTheFloorAboveItAndInACorner)
{
    const Water w;
    const auto p = latticeTank(w, false);
    const auto v =
        sampleOnce<2>("  p: { type: wallPressure, points: [(0.1 0), (0.1 0.003), (0 0), (0.2 0)] }\n", p, onTank(p));
    ASSERT_EQ(v.size(), 4u);
    EXPECT_NEAR(v[0], rhoGH(w), 0.01 * rhoGH(w));
    const double at3mm = w.rho0 * w.g * (w.H - 0.003);
    EXPECT_NEAR(v[1], at3mm, 0.01 * at3mm);
    EXPECT_NEAR(v[2], rhoGH(w), 0.01 * rhoGH(w));
    EXPECT_NEAR(v[3], rhoGH(w), 0.01 * rhoGH(w));
    std::printf("wallPressure: floor %.6g Pa, 3 mm up %.6g Pa (hydrostatic %.6g), corners %.6g, %.6g Pa; rho0 g H "
                "= %.6g Pa\n",
                v[0], v[1], at3mm, v[2], v[3], rhoGH(w));
}

TEST(WallPressure, WithoutTheCorrectionAFloorReadsTheFluidAboveIt)
{
    // Without the correction the floor reads the pressure at the centroid of the fluid it
    // sees, 0.66 dx up for the cubic spline: lower, by rho0 g 0.66 dx.
    const Water w;
    const auto p = latticeTank(w, false);
    const auto v =
        sampleOnce<2>("  p: { type: wallPressure, points: [(0.1 0)], hydrostaticCorrection: no }\n", p, onTank(p));
    ASSERT_EQ(v.size(), 1u);
    EXPECT_LT(v[0], rhoGH(w));
    const double deficit = (rhoGH(w) - v[0]) / (w.rho0 * w.g * w.dx);
    EXPECT_GT(deficit, 0.5);
    EXPECT_LT(deficit, 0.8);
    std::printf("wallPressure without correction: %.6g Pa, %.3f dx of water below rho0 g H\n", v[0], deficit);
}

TEST(WallPressure, DryPointsReadZero)
{
    const Water w;
    const auto p = latticeTank(w, false);
    // On the side wall above the water, far away, and (minWeight 0.3 above the corner's
    // quarter support, 0.25) the corner; minWeight 0.2 keeps the corner wet.
    const auto v = sampleOnce<2>("  dry: { type: wallPressure, points: [(0 0.13), (5 5)] }\n"
                                 "  strict: { type: wallPressure, points: [(0 0)], minWeight: 0.3 }\n"
                                 "  loose: { type: wallPressure, points: [(0 0)], minWeight: 0.2 }\n",
                                 p, onTank(p));
    ASSERT_EQ(v.size(), 4u);
    EXPECT_EQ(v[0], 0.0);
    EXPECT_EQ(v[1], 0.0);
    EXPECT_EQ(v[2], 0.0);
    EXPECT_NEAR(v[3], rhoGH(w), 0.01 * rhoGH(w));
}

TEST(WallPressure, GaugePressureAboveTheRestPressure)
{
    // An equation of state with p(rho0) = 1e5 Pa: the probe reads the same gauge pressure.
    const Water w;
    auto p = latticeTank(w, false);
    for (std::size_t i = 0; i < p.fluidCount; ++i) p.pressure[i] += 1e5;
    auto on = onTank(p);
    on.restPressure = 1e5;
    const auto v = sampleOnce<2>("  p: { type: wallPressure, points: [(0.1 0)] }\n", p, on);
    ASSERT_EQ(v.size(), 1u);
    EXPECT_NEAR(v[0], rhoGH(w), 0.01 * rhoGH(w));
}

// The floor carries the weight of the water, rho0 g H L per unit depth, within 2%; a side wall
// 1/2 rho0 g H^2 within 3%: its elements near the surface are where the integral is off
// (the first spacing below the surface, and an element above it that the water's support
// still reaches reads a small negative pressure), (dx/H)^2 of it on the lattice.
TEST(WallForce, FloorAndSideWallsOfLatticeWalls)
{
    const Water w;
    const auto p = latticeTank(w, false);
    const auto v = sampleOnce<2>("  floor: { type: wallForce, region: floor }\n"
                                 "  left:  { type: wallForce, region: left }\n"
                                 "  right: { type: wallForce, region: right }\n",
                                 p, onTank(p));
    // Each entry: F, Fp, Fv, two components each; at rest and without nu, F = Fp and Fv = 0.
    ASSERT_EQ(v.size(), 18u);
    const double weight = rhoGH(w) * w.L, side = 0.5 * rhoGH(w) * w.H;
    EXPECT_NEAR(v[0], 0.0, 1e-6 * weight);
    EXPECT_NEAR(v[1], -weight, 0.02 * weight); // down, into the floor
    EXPECT_NEAR(v[6], -side, 0.03 * side);     // the left wall is pushed to -x
    EXPECT_NEAR(v[7], 0.0, 1e-6 * side);
    EXPECT_NEAR(v[12], side, 0.03 * side);
    EXPECT_NEAR(v[13], 0.0, 1e-6 * side);
    for (std::size_t entry = 0; entry < 18; entry += 6)
        for (std::size_t d = 0; d < 2; ++d) {
            EXPECT_EQ(v[entry + 2 + d], v[entry + d]);
            EXPECT_EQ(v[entry + 4 + d], 0.0);
        }
    std::printf("wallForce, lattice: floor Fy %.6g N/m (rho0 g H L = %.6g, %.4f%%), left Fx %.6g, right Fx %.6g N/m "
                "(rho0 g H^2/2 = %.6g, %.4f%%)\n",
                v[1], -weight, 100 * (-v[1] / weight - 1), v[6], v[12], side, 100 * (v[12] / side - 1));
}

TEST(WallForce, OneRegionWithCornersCountsEachFaceOnce)
{
    // The corner cells own no face: the side walls cancel, the floor carries the weight.
    const Water w;
    const auto p = latticeTank(w, true);
    const auto v = sampleOnce<2>("  tank: { type: wallForce, region: tank }\n", p, onTank(p));
    ASSERT_EQ(v.size(), 6u);
    const double weight = rhoGH(w) * w.L;
    EXPECT_NEAR(v[0], 0.0, 1e-6 * weight);
    EXPECT_NEAR(v[1], -weight, 0.02 * weight);
}

TEST(WallForce, SurfaceWallsOfOneRow)
{
    // genParticles' placement surface, layers 0: particles dx/2 apart on the sides.
    const Water w;
    auto p = waterColumn<2>(w);
    addSurfaceWall(p, "tank", V2(0, 0), V2(w.L, 0.15), {true, false, true, false});
    addSurfaceWall(p, "right", V2(0, 0), V2(w.L, 0.15), {false, true, false, false});
    const auto v = sampleOnce<2>("  tank:  { type: wallForce, region: tank }\n"
                                 "  right: { type: wallForce, region: right }\n",
                                 p, onTank(p));
    ASSERT_EQ(v.size(), 12u);
    const double weight = rhoGH(w) * w.L, side = 0.5 * rhoGH(w) * w.H;
    EXPECT_NEAR(v[0], -side, 0.03 * side);
    EXPECT_NEAR(v[1], -weight, 0.02 * weight);
    EXPECT_NEAR(v[6], side, 0.03 * side);
    EXPECT_NEAR(v[7], 0.0, 1e-6 * side);
    std::printf("wallForce, surface: Fx %.6g, Fy %.6g (%.4f%%), right Fx %.6g N/m (%.4f%%)\n", v[0], v[1],
                100 * (-v[1] / weight - 1), v[6], 100 * (v[6] / side - 1));
}

TEST(WallForce, ThreeDimensionsLatticeBox)
{
    // A box of lattice walls on five sides (open top): the floor carries rho0 g H L^2, the
    // four sides cancel.
    Water w;
    w.dx = 0.01;
    w.H = 0.1;
    w.L = 0.12;
    auto p = waterColumn<3>(w);
    addLatticeWall<3>(p, "tank", V3(0, 0, 0), V3(w.L, w.L, 0.13), {true, true, true, true, true, false});
    const auto v = sampleOnce<3>("  tank: { type: wallForce, region: tank }\n"
                                 "  p: { type: wallPressure, points: [(0.06 0.06 0), (0 0 0)], minWeight: 0.05 }\n",
                                 p, onTank(p));
    ASSERT_EQ(v.size(), 11u); // F, Fp, Fv: three components each; then the two pressures
    const double weight = rhoGH(w) * w.L * w.L;
    EXPECT_NEAR(v[0], 0.0, 1e-6 * weight);
    EXPECT_NEAR(v[1], 0.0, 1e-6 * weight);
    EXPECT_NEAR(v[2], -weight, 0.02 * weight);
    EXPECT_NEAR(v[9], rhoGH(w), 0.01 * rhoGH(w));
    EXPECT_NEAR(v[10], rhoGH(w), 0.01 * rhoGH(w)); // the corner of three walls, an eighth of a support
    std::printf("wallForce 3-D: Fz %.6g N (rho0 g H L^2 = %.6g, %.4f%%)\n", v[2], -weight, 100 * (-v[2] / weight - 1));
}

namespace {

// The InputError of the first sample of a wallForce entry on particles p.
template <int Dim>
InputError sampleError(const std::string& entry, const ParticleSet<Dim>& p)
{
    TempCase tempCase;
    auto objects = makeFunctionObjects<Dim>(functionsOf(entry), tempCase.path(), "0", onTank(p));
    return errorOf([&] { objects.at(0)->execute(p, 0.0, 0); });
}

bool mentions(const std::string& text, const std::string& word)
{
    return text.find(word) != std::string::npos;
}

} // namespace

TEST(WallForce, RefusesLayoutsItCannotIntegrate)
{
    const Water w;
    {
        // Lattice walls off the grid (rows along a curve of a geometry file).
        auto p = latticeTank(w, false);
        p.position.back() += V2(0.3 * w.dx, 0.0);
        const auto e = sampleError<2>("  f: { type: wallForce, region: right }\n", p);
        EXPECT_EQ(e.key(), "functions.f.region");
        EXPECT_TRUE(mentions(e.problem(), "not on a grid")) << e.what();
    }
    {
        // Surface walls with a row behind them.
        auto p = waterColumn<2>(w);
        addSurfaceWall(p, "floor", V2(0, 0), V2(w.L, 0.15), {false, false, true, false});
        std::vector<V2> x, n;
        for (std::size_t i = p.fluidCount; i < p.size(); ++i) {
            x.push_back(p.position[i] - V2(0, w.dx));
            n.push_back(p.normal[i]);
        }
        for (std::size_t k = 0; k < x.size(); ++k) {
            p.position.push_back(x[k]);
            p.normal.push_back(n[k]);
            p.velocity.push_back(V2::Zero());
            p.mass.push_back(p.mass.back());
            p.density.push_back(w.rho0);
            p.pressure.push_back(0.0);
            p.region.push_back(1);
            p.id.push_back(static_cast<std::int64_t>(p.id.size()));
        }
        const auto e = sampleError<2>("  f: { type: wallForce, region: floor }\n", p);
        EXPECT_EQ(e.key(), "functions.f.region");
        EXPECT_TRUE(mentions(e.problem(), "behind")) << e.what();
        EXPECT_TRUE(mentions(e.hint(), "layers: 0")) << e.what();
    }
    {
        // Surface walls in 3-D.
        Water w3;
        w3.dx = 0.01;
        w3.L = 0.05;
        auto p = waterColumn<3>(w3);
        std::vector<V3> x, n;
        for (int i = 0; i <= 10; ++i)
            for (int j = 0; j <= 10; ++j) {
                x.push_back(V3(0.005 * i, 0.005 * j, 0.0));
                n.push_back(V3(0, 0, 1));
            }
        addWall<3>(p, "floor", RegionPlacement::surface, x, n, 0.025);
        const auto e = sampleError<3>("  f: { type: wallForce, region: floor }\n", p);
        EXPECT_EQ(e.key(), "functions.f.region");
        EXPECT_TRUE(mentions(e.problem(), "2-D only")) << e.what();
    }
}

namespace {

// Water 0.1 m deep over a lattice floor, sheared: u = U y/H everywhere, the floor's particles
// (y < 0) included, so that the viscous terms see one linear profile across the wall. The middle
// of the floor, 0.05 < x < 0.15 (a full support of fluid on either side), is the region "patch".
ParticleSet<2> shearedLayer(const Water& w, double U)
{
    auto p = latticeTank(w, false);
    const auto patch = static_cast<std::int32_t>(p.regions.size());
    p.regions.push_back({"patch", ParticleKind::wall, RegionPlacement::lattice});
    for (std::size_t j = p.fluidCount; j < p.size(); ++j)
        if (p.regions[static_cast<std::size_t>(p.region[j])].name == "floor" && p.position[j].x() > 0.05 &&
            p.position[j].x() < 0.15)
            p.region[j] = patch;
    for (std::size_t k = 0; k < p.size(); ++k) p.velocity[k] = V2(U * p.position[k].y() / w.H, 0.0);
    return p;
}

} // namespace

// The shear of a linear profile on a wall: mu U/H per unit length, of the patch's length 0.1 m,
// along the flow. The Morris sum is the flux of a second-order-consistent Laplacian through the
// wall, exact for a linear field up to the lattice's sampling of the kernel and the 0.01 h^2 in
// its denominator: within 2% (the measured error is printed).
TEST(WallForce, ViscousShearOfALinearProfileIsMuUOverH)
{
    const Water w;
    const double U = 0.5, nu = 1e-3, length = 0.1;
    const auto p = shearedLayer(w, U);
    auto on = onTank(p);
    on.rho0 = w.rho0;
    on.nu = nu;
    const auto v = sampleOnce<2>("  patch: { type: wallForce, region: patch }\n", p, on);
    ASSERT_EQ(v.size(), 6u);
    const double shear = w.rho0 * nu * U / w.H * length;
    EXPECT_NEAR(v[4], shear, 0.02 * shear); // Fvx: the wall is dragged along the flow
    EXPECT_NEAR(v[5], 0.0, 1e-9 * shear);
    EXPECT_NEAR(v[0], v[2] + v[4], 1e-9 * std::abs(v[2])); // the total, as written (10 digits)
    std::printf("wallForce viscous: Fvx %.6g N/m, mu U/H L = %.6g N/m (%.4f%%)\n", v[4], shear,
                100 * (v[4] / shear - 1));
    // Without nu there is no laminar shear.
    const auto none = sampleOnce<2>("  patch: { type: wallForce, region: patch }\n", p, onTank(p));
    EXPECT_EQ(none[4], 0.0);
}

// The moments about CofR: the floor's weight acts at its middle, the hydrostatic load on the left
// wall at H/3 above the floor; and moved to another point the moment changes by (c1 - c2) x F.
TEST(WallForce, MomentsAboutCofR)
{
    const Water w;
    const auto p = latticeTank(w, false);
    const auto v = sampleOnce<2>("  floor: { type: wallForce, region: floor, CofR: (0 0) }\n"
                                 "  left:  { type: wallForce, region: left, CofR: (0 0) }\n",
                                 p, onTank(p));
    ASSERT_EQ(v.size(), 18u); // per entry: F, Fp, Fv (x y), then Mz, Mpz, Mvz
    const double weight = rhoGH(w) * w.L, side = 0.5 * rhoGH(w) * w.H;
    EXPECT_NEAR(v[6], -weight * w.L / 2, 0.02 * weight * w.L / 2); // clockwise: down at x = L/2
    EXPECT_EQ(v[6], v[7]);
    EXPECT_EQ(v[8], 0.0);
    EXPECT_NEAR(v[15], side * w.H / 3, 0.05 * side * w.H / 3); // -x at y = H/3
    std::printf("wallForce moments: floor Mz %.6g N m/m (-rho0 g H L^2/2 = %.6g), left Mz %.6g (rho0 g H^3/6 = %.6g)\n",
                v[6], -weight * w.L / 2, v[15], side * w.H / 3);

    // The sheared layer, about two points: M(c2) = M(c1) + (c1 - c2) x F, for each part.
    const auto sheared = shearedLayer(w, 0.5);
    auto on = onTank(sheared);
    on.nu = 1e-3;
    const auto a = sampleOnce<2>("  f: { type: wallForce, region: patch, CofR: (0 0) }\n", sheared, on);
    const auto b = sampleOnce<2>("  f: { type: wallForce, region: patch, CofR: (0.3 -0.2) }\n", sheared, on);
    ASSERT_EQ(a.size(), 9u);
    ASSERT_EQ(b.size(), 9u);
    const V2 c1(0, 0), c2(0.3, -0.2);
    for (std::size_t part = 0; part < 3; ++part) {
        const V2 F(a[2 * part], a[2 * part + 1]);
        const V2 d = c1 - c2;
        const double shifted = a[6 + part] + (d.x() * F.y() - d.y() * F.x());
        // the values as written, to 10 digits
        const double written = 1e-9 * (std::abs(a[6 + part]) + std::abs(d.x() * F.y()) + std::abs(d.y() * F.x()));
        EXPECT_NEAR(b[6 + part], shifted, written) << "part " << part;
    }
    EXPECT_GT(std::abs(a[8]), 0.0); // the viscous part has a moment of its own
}
