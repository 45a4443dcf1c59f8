// Pair terms of the momentum equation are antisymmetric: on a closed set of fluid
// particles the total momentum change (gravity aside) is zero to round-off, for every
// kernel and viscosity.
#include "PairLoopTesting.hpp"
#include "ParticleSets.hpp"
#include "neighbours/CellList.hpp"
#include "sph/EquationOfState.hpp"
#include "sph/FluidRates.hpp"
#include "sph/KernelRegistry.hpp"
#include "sph/density/ShepardFilter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace marea;

namespace {

using particleSets::randomFluid;

template <int Dim, class Visc>
void checkMomentum(const std::string& kernelName)
{
    auto p = randomFluid<Dim>(Dim == 2 ? 400 : 1000, 0.01, 7);
    std::visit(
        [&](const auto& kernel) {
            const Vector<Dim> lower = Vector<Dim>::Constant(-0.1), upper = Vector<Dim>::Constant(0.5);
            CellList<Dim> cells(lower, upper, kernel.radius());
            ASSERT_FALSE(cells.build(p.position));
            PairSetup<Dim> model;
            model.viscosity = {1.0e-3, 0.1, 0.2, 20.0, p.h, 0.01 * p.h * p.h};
            model.xsphEpsilon = 0.5;
            model.gravity = Vector<Dim>::Zero();
            const auto rates = pairLoopTesting::ratesOf<Visc>(p, cells, kernel, model);
            Vector<Dim> total = Vector<Dim>::Zero();
            double scale = 0.0;
            for (std::size_t i = 0; i < p.size(); ++i) {
                total += p.mass[i] * rates.acceleration[i];
                scale += p.mass[i] * rates.acceleration[i].norm();
            }
            ASSERT_GT(scale, 0.0);
            EXPECT_LT(total.norm(), 1e-13 * scale) << "total " << total.transpose();
        },
        makeKernel<Dim>(kernelName, p.h));
}

} // namespace

TEST(PairForces, MomentumConserved2D)
{
    for (const auto& k : kernelNames()) {
        SCOPED_TRACE(k);
        checkMomentum<2, NoViscosity>(k);
        checkMomentum<2, MorrisViscosity>(k);
        checkMomentum<2, ArtificialViscosity>(k);
        checkMomentum<2, MorrisArtificialViscosity>(k);
    }
}

TEST(PairForces, MomentumConserved3D)
{
    checkMomentum<3, MorrisArtificialViscosity>("cubicSpline");
    checkMomentum<3, ArtificialViscosity>("wendlandC2");
}

TEST(PairForces, UniformStateAtRestHasNoInteriorForce)
{
    // A lattice at uniform density and rest: pressure forces cancel on interior particles.
    ParticleSet<2> p = particleSets::lattice(20, 20, 0.01, Vector<2>::Zero());
    std::fill(p.pressure.begin(), p.pressure.end(), 100.0);
    const CubicSpline<2> kernel(p.h);
    CellList<2> cells(Vector<2>(0, 0), Vector<2>(0.2, 0.2), kernel.radius());
    ASSERT_FALSE(cells.build(p.position));
    PairSetup<2> model;
    const auto rates = pairLoopTesting::ratesOf<NoViscosity>(p, cells, kernel, model);
    const std::size_t centre = 10 * 20 + 10;
    EXPECT_LT(rates.acceleration[centre].norm(), 1e-10);
    EXPECT_NEAR(rates.densityRate[centre], 0.0, 1e-12);

    // Shepard leaves a uniform density unchanged in the interior.
    std::vector<double> scratch;
    ShepardFilter{}.apply(p, cells, kernel, false, scratch);
    EXPECT_NEAR(p.density[centre], 1000.0, 1e-9);
}

TEST(ShepardFilter, ReducesRandomNoise)
{
    auto p = randomFluid<2>(900, 0.01, 3);
    // Put the particles on a lattice so only the density is noisy.
    for (int a = 0; a < 30; ++a)
        for (int b = 0; b < 30; ++b)
            p.position[static_cast<std::size_t>(a * 30 + b)] = Vector<2>((a + 0.5) * 0.01, (b + 0.5) * 0.01);
    for (auto& m : p.mass) m = 0.1;
    auto spread = [&] {
        double mean = 0.0, var = 0.0;
        std::vector<std::size_t> interior;
        for (int a = 5; a < 25; ++a)
            for (int b = 5; b < 25; ++b) interior.push_back(static_cast<std::size_t>(a * 30 + b));
        for (auto i : interior) mean += p.density[i];
        mean /= static_cast<double>(interior.size());
        for (auto i : interior) var += (p.density[i] - mean) * (p.density[i] - mean);
        return std::sqrt(var / static_cast<double>(interior.size()));
    };
    const double before = spread();
    const CubicSpline<2> kernel(p.h);
    CellList<2> cells(Vector<2>(0, 0), Vector<2>(0.3, 0.3), kernel.radius());
    ASSERT_FALSE(cells.build(p.position));
    std::vector<double> scratch;
    ShepardFilter{}.apply(p, cells, kernel, false, scratch);
    EXPECT_LT(spread(), 0.5 * before);
}
