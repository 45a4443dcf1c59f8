// Known answers for the optional terms of the formulation: XSPH, heat conduction, density
// diffusion, periodic lattices, and the time integrators.
#include "ParticleSets.hpp"
#include "neighbours/CellList.hpp"
#include "sph/EquationOfState.hpp"
#include "sph/FluidRates.hpp"
#include "sph/KernelRegistry.hpp"
#include "sph/MlsFilter.hpp"
#include "sph/ShepardFilter.hpp"
#include "time/PredictorCorrector.hpp"
#include "time/Symplectic.hpp"
#include "time/Verlet.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace marea;

namespace {

using particleSets::lattice;

PairModel<2> plainModel(double h)
{
    PairModel<2> m;
    m.viscosity = {1e-3, 0.1, 0.0, 10.0, h, 0.01 * h * h};
    m.wallsInSums = false;
    m.repulsiveWalls = false;
    return m;
}

template <class Visc = MorrisArtificialViscosity>
RateFields<2> ratesOf(const ParticleSet<2>& p, const CellList<2>& cells, const PairModel<2>& model)
{
    RateFields<2> rates;
    rates.resize(p.size());
    computeRates<2, CubicSpline<2>, Visc>(p, cells, CubicSpline<2>(p.h), model, WallFields<2>{}, rates);
    return rates;
}

} // namespace

TEST(Xsph, LeavesUniformVelocityUnchanged)
{
    auto p = lattice(12, 12, 0.01, Vector<2>(0.3, -0.2));
    CellList<2> cells(Vector<2>(0, 0), Vector<2>(0.12, 0.12), 2 * p.h);
    ASSERT_FALSE(cells.build(p.position));
    auto model = plainModel(p.h);
    model.xsphEpsilon = 0.5;
    const auto rates = ratesOf(p, cells, model);
    for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(rates.xsph[i], Vector<2>::Zero());
}

TEST(Xsph, SmoothsVelocityTowardNeighbours)
{
    auto p = lattice(12, 12, 0.01, Vector<2>::Zero());
    const std::size_t centre = 6 * 12 + 6;
    p.velocity[centre] = Vector<2>(1.0, 0.0);
    CellList<2> cells(Vector<2>(0, 0), Vector<2>(0.12, 0.12), 2 * p.h);
    ASSERT_FALSE(cells.build(p.position));
    auto model = plainModel(p.h);
    model.xsphEpsilon = 0.5;
    const auto rates = ratesOf(p, cells, model);
    EXPECT_LT(rates.xsph[centre][0], 0.0);     // slowed toward its neighbours
    EXPECT_GT(rates.xsph[centre + 1][0], 0.0); // a neighbour dragged along
    EXPECT_NEAR(rates.xsph[centre][1], 0.0, 1e-15);
}

TEST(HeatConduction, ConservesEnergyAndFlowsFromHotToCold)
{
    auto p = lattice(20, 10, 0.01, Vector<2>::Zero());
    p.temperature.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) p.temperature[i] = p.position[i][0] < 0.1 ? 60.0 : 20.0;
    CellList<2> cells(Vector<2>(0, 0), Vector<2>(0.2, 0.1), 2 * p.h);
    ASSERT_FALSE(cells.build(p.position));
    auto model = plainModel(p.h);
    model.conduction = true;
    model.conductionScale = 2.0 * 0.58 / 4181.3;
    const auto rates = ratesOf<NoViscosity>(p, cells, model);
    double total = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        total += p.mass[i] * rates.temperatureRate[i];
        scale += p.mass[i] * std::fabs(rates.temperatureRate[i]);
        if (p.position[i][0] < 0.1)
            EXPECT_LE(rates.temperatureRate[i], 1e-18) << "the hot half cools";
        else
            EXPECT_GE(rates.temperatureRate[i], -1e-18) << "the cold half warms";
    }
    ASSERT_GT(scale, 0.0);
    EXPECT_LT(std::fabs(total), 1e-14 * scale);
}

TEST(HeatConduction, MatchesFourierFluxAcrossAnInterface)
{
    // A linear temperature T = 20 + 100 x has no Laplacian: interior rates vanish.
    auto p = lattice(20, 20, 0.01, Vector<2>::Zero());
    p.temperature.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) p.temperature[i] = 20.0 + 100.0 * p.position[i][0];
    CellList<2> cells(Vector<2>(0, 0), Vector<2>(0.2, 0.2), 2 * p.h);
    ASSERT_FALSE(cells.build(p.position));
    auto model = plainModel(p.h);
    model.conduction = true;
    model.conductionScale = 1.0;
    const auto rates = ratesOf<NoViscosity>(p, cells, model);
    EXPECT_NEAR(rates.temperatureRate[10 * 20 + 10], 0.0, 1e-9);
}

TEST(DensityDiffusion, UniformDensityGivesNothing)
{
    auto p = lattice(12, 12, 0.01, Vector<2>::Zero());
    CellList<2> cells(Vector<2>(0, 0), Vector<2>(0.12, 0.12), 2 * p.h);
    ASSERT_FALSE(cells.build(p.position));
    for (const auto type : {DensityDiffusion::molteniColagrossi, DensityDiffusion::fourtakas}) {
        auto model = plainModel(p.h);
        model.diffusion = type;
        model.diffusionScale = 0.1 * p.h * 10.0;
        const auto rates = ratesOf(p, cells, model);
        for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(rates.densityRate[i], 0.0);
    }
}

TEST(DensityDiffusion, FourtakasKeepsHydrostaticDensityMolteniDoesNot)
{
    // A column at the hydrostatic density of the linear EOS, rho = rho0 + rho0 g (H - y)/c0^2:
    // the Fourtakas correction removes exactly the hydrostatic difference between every pair,
    // so no particle gets diffusion; Molteni-Colagrossi diffuses the density gradient wherever
    // the kernel support is cut (at the free surface, here the top rows).
    const double c0 = 20.0, rho0 = 1000.0, H = 0.4, g = 9.81;
    auto p = lattice(12, 40, 0.01, Vector<2>::Zero());
    for (std::size_t i = 0; i < p.size(); ++i) p.density[i] = rho0 + rho0 * g * (H - p.position[i][1]) / (c0 * c0);
    CellList<2> cells(Vector<2>(0, 0), Vector<2>(0.12, 0.4), 2 * p.h);
    ASSERT_FALSE(cells.build(p.position));
    auto model = plainModel(p.h);
    model.gravity = Vector<2>(0.0, -g);
    model.diffusionScale = 0.1 * p.h * c0;
    model.rho0 = rho0;
    model.eosB = c0 * c0 * rho0; // the linear EOS as Tait with gamma = 1
    model.eosGamma = 1.0;
    model.diffusion = DensityDiffusion::fourtakas;
    const auto fourtakas = ratesOf<NoViscosity>(p, cells, model);
    model.diffusion = DensityDiffusion::molteniColagrossi;
    const auto molteni = ratesOf<NoViscosity>(p, cells, model);
    const std::size_t top = 6 * 40 + 39;
    for (std::size_t i = 0; i < p.size(); ++i) EXPECT_NEAR(fourtakas.densityRate[i], 0.0, 1e-10);
    EXPECT_GT(std::fabs(molteni.densityRate[top]), 1e-3);
}

TEST(Periodic, LatticeWithUniformVelocityKeepsIt)
{
    // Doubly periodic 16 x 16 lattice moving at a uniform velocity: 200 steps later every
    // particle still has that velocity and density, to round-off.
    const double dx = 0.01;
    auto p = lattice(16, 16, dx, Vector<2>(0.7, -0.3));
    for (auto& x : p.pressure) x = 50.0;
    CellList<2> cells(Vector<2>(0, 0), Vector<2>(0.16, 0.16), 2 * p.h, {true, true});
    auto model = plainModel(p.h);
    model.xsphEpsilon = 0.5;
    RateFields<2> rates;
    rates.resize(p.size());
    const CubicSpline<2> kernel(p.h);
    auto evaluate = [&](RateFields<2>& r) {
        for (auto& x : p.position) cells.wrap(x);
        ASSERT_FALSE(cells.build(p.position));
        computeRates<2, CubicSpline<2>, MorrisArtificialViscosity>(p, cells, kernel, model, WallFields<2>{}, r);
    };
    evaluate(rates);
    PredictorCorrector<2> integrator;
    for (int step = 0; step < 200; ++step) {
        integrator.step(p, 1e-4, 1000.0, rates, evaluate);
        evaluate(rates);
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
        EXPECT_NEAR(p.velocity[i][0], 0.7, 1e-12);
        EXPECT_NEAR(p.velocity[i][1], -0.3, 1e-12);
        EXPECT_NEAR(p.density[i], 1000.0, 1e-9);
    }
}

// A lone particle under gravity: every integrator is exact for a constant acceleration.
template <class Integrator> void checkFreeFall(Integrator integrator)
{
    ParticleSet<2> p = lattice(1, 1, 0.01, Vector<2>(1.0, 2.0));
    const Vector<2> x0 = p.position[0], v0 = p.velocity[0], g(0.0, -9.81);
    RateFields<2> rates;
    rates.resize(1);
    auto evaluate = [&](RateFields<2>& r) { r.acceleration[0] = g; };
    evaluate(rates);
    const double dt = 1e-3;
    for (int step = 0; step < 500; ++step) {
        integrator.step(p, dt, 1000.0, rates, evaluate);
        evaluate(rates);
    }
    const double t = 500 * dt;
    const Vector<2> exact = x0 + t * v0 + 0.5 * t * t * g;
    EXPECT_NEAR((p.position[0] - exact).norm(), 0.0, 1e-10);
    EXPECT_NEAR((p.velocity[0] - (v0 + t * g)).norm(), 0.0, 1e-10);
}

TEST(Integrators, ExactForConstantAcceleration)
{
    checkFreeFall(PredictorCorrector<2>{});
    checkFreeFall(Symplectic<2>{});
    checkFreeFall(Verlet<2>{40});
}

TEST(MlsFilter, KeepsUniformAndLinearDensityEverywhereAndSmoothsNoise)
{
    // First-order consistency: a uniform and a linear density come through unchanged, also
    // at the edges of the block where the kernel support is cut (Shepard bends a linear
    // field there).
    auto p = lattice(16, 16, 0.01, Vector<2>::Zero());
    CellList<2> cells(Vector<2>(0, 0), Vector<2>(0.16, 0.16), 2 * p.h);
    ASSERT_FALSE(cells.build(p.position));
    const CubicSpline<2> kernel(p.h);
    std::vector<double> scratch;
    for (std::size_t i = 0; i < p.size(); ++i) p.mass[i] = p.density[i] * 0.01 * 0.01;
    applyMlsFilter(p, cells, kernel, false, scratch);
    for (std::size_t i = 0; i < p.size(); ++i) EXPECT_NEAR(p.density[i], 1000.0, 1e-9);

    for (std::size_t i = 0; i < p.size(); ++i) {
        p.density[i] = 1000.0 + 50.0 * p.position[i][1];
        p.mass[i] = p.density[i] * 0.01 * 0.01;
    }
    auto linear = p;
    applyMlsFilter(linear, cells, kernel, false, scratch);
    auto shepard = p;
    applyShepardFilter(shepard, cells, kernel, false, scratch);
    double mlsError = 0.0, shepardError = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        mlsError = std::max(mlsError, std::fabs(linear.density[i] - p.density[i]));
        shepardError = std::max(shepardError, std::fabs(shepard.density[i] - p.density[i]));
    }
    EXPECT_LT(mlsError, 1e-9);
    EXPECT_GT(shepardError, 1e-3) << "Shepard is only zeroth order";

    // Noise on a uniform field: reduced.
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> noise(-5.0, 5.0);
    auto noisy = lattice(16, 16, 0.01, Vector<2>::Zero());
    for (auto& rho : noisy.density) rho += noise(rng);
    auto spread = [](const ParticleSet<2>& q) {
        double s = 0.0;
        for (int a = 4; a < 12; ++a)
            for (int b = 4; b < 12; ++b) s += std::pow(q.density[static_cast<std::size_t>(a * 16 + b)] - 1000.0, 2);
        return std::sqrt(s / 64.0);
    };
    const double before = spread(noisy);
    applyMlsFilter(noisy, cells, kernel, false, scratch);
    EXPECT_LT(spread(noisy), 0.6 * before);
}
