// The pair loop's instruction-set variants (sph/PairLoopTargets.hpp) and its four-lane passes:
//  - every variant this machine runs gives the baseline's rates bit for bit, with every term on
//    (walls, Monaghan's force, XSPH, Fourtakas' diffusion, conduction, transport velocity);
//  - the rates equal a plain double loop over all pairs to round-off, also where more candidates
//    crowd around a particle than one pass of the loop holds (a kernel support of 700 candidates),
//    and the pairs it counts for the log are the pairs within the support.
#include "PairLoopTesting.hpp"
#include "ParticleSets.hpp"
#include "core/InstructionSet.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

using namespace marea;
using namespace marea::pairLoopTesting;

namespace {

template <int Dim>
PairSetup<Dim> everyTerm(const ParticleSet<Dim>& p)
{
    PairSetup<Dim> m;
    m.viscosity = {1e-3, 0.1, 0.05, 20.0, p.h, 0.01 * p.h * p.h};
    m.repulsive = {0.02 * 20.0 * 20.0, p.h, 0.5 * p.dx};
    m.xsphEpsilon = 0.5;
    m.gravity = Vector<Dim>::Zero();
    m.gravity[Dim - 1] = -9.81;
    m.diffusion = DensityDiffusionKind::fourtakas;
    m.diffusionScale = 0.1 * p.h * 20.0;
    m.eosB = 1000.0 * 400.0 / 7.0;
    m.eosGamma = 7.0;
    m.conduction = true;
    m.conductionScale = 0.5;
    m.backgroundPressure = 1e4;
    return m;
}

template <int Dim>
ParticleSet<Dim> withTemperatureAndCorrection(ParticleSet<Dim> p, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.temperature.push_back(20.0 + 10.0 * unit(rng));
        Vector<Dim> c;
        for (int d = 0; d < Dim; ++d) c[d] = 1e-3 * (unit(rng) - 0.5);
        p.transportCorrection.push_back(c);
    }
    return p;
}

template <int Dim>
bool sameBits(const std::vector<Vector<Dim>>& a, const std::vector<Vector<Dim>>& b)
{
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vector<Dim>)) == 0;
}
bool sameBits(const std::vector<double>& a, const std::vector<double>& b)
{
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// Every value finite, and not every one zero: rates that compare equal bit for bit are only
// worth comparing if they are numbers the terms made.
template <class T>
void expectFiniteAndNotAllZero(const std::vector<T>& values, const char* field)
{
    bool nonZero = false;
    for (const T& v : values) {
        if constexpr (std::is_same_v<T, double>) {
            ASSERT_TRUE(std::isfinite(v)) << field;
            nonZero = nonZero || v != 0.0;
        } else {
            ASSERT_TRUE(v.allFinite()) << field;
            nonZero = nonZero || !v.isZero(0.0);
        }
    }
    EXPECT_TRUE(nonZero) << field << " is zero everywhere: the term is not on";
}

template <int Dim>
void expectEveryVariantAlike()
{
    const int side = Dim == 2 ? 12 : 6;
    ParticleSet<Dim> p = particleSets::jitteredLattice<Dim>(side, 0.01, 0.2, 7);
    particleSets::addWallLayers(p, side, 2, 8);
    p = withTemperatureAndCorrection(p, 9);
    const CubicSpline<Dim> kernel(p.h);
    const CellList<Dim> cells = cellsAround(p, kernel.radius(), 2);
    const PairSetup<Dim> model = everyTerm(p);
    WallFields<Dim> walls = ownWallFields(p);
    for (std::size_t w = p.fluidCount; w < p.size(); ++w) {
        walls.conducts[w] = w % 2;
        walls.conductionTemperature[w] = 15.0;
        walls.viscousVelocity[w] = -p.velocity[w]; // a mirror, so the mirrored velocity is read
    }
    const InstructionSet chosen = pairLoopInstructionSet();
    usePairLoopInstructionSet(InstructionSet::baseline);
    const RateFields<Dim> reference = ratesOf<MorrisArtificialViscosity>(p, cells, kernel, model, walls);
    expectFiniteAndNotAllZero(reference.acceleration, "acceleration");
    expectFiniteAndNotAllZero(reference.densityRate, "densityRate");
    expectFiniteAndNotAllZero(reference.xsph, "xsph");
    expectFiniteAndNotAllZero(reference.temperatureRate, "temperatureRate");
    expectFiniteAndNotAllZero(reference.backgroundAcceleration, "backgroundAcceleration");
    if (supportedInstructionSets().size() < 2) {
        usePairLoopInstructionSet(chosen);
        GTEST_SKIP() << "this machine runs only the baseline instruction set: no other variant to compare with";
    }
    for (const InstructionSet isa : supportedInstructionSets()) {
        usePairLoopInstructionSet(isa);
        const RateFields<Dim> r = ratesOf<MorrisArtificialViscosity>(p, cells, kernel, model, walls);
        EXPECT_TRUE(sameBits(r.acceleration, reference.acceleration)) << describe(isa);
        EXPECT_TRUE(sameBits(r.densityRate, reference.densityRate)) << describe(isa);
        EXPECT_TRUE(sameBits(r.xsph, reference.xsph)) << describe(isa);
        EXPECT_TRUE(sameBits(r.temperatureRate, reference.temperatureRate)) << describe(isa);
        EXPECT_TRUE(sameBits(r.backgroundAcceleration, reference.backgroundAcceleration)) << describe(isa);
    }
    usePairLoopInstructionSet(chosen);
}

TEST(PairLoopTargets, EveryInstructionSetGivesTheBaselineBitForBit2D)
{
    expectEveryVariantAlike<2>();
}
TEST(PairLoopTargets, EveryInstructionSetGivesTheBaselineBitForBit3D)
{
    expectEveryVariantAlike<3>();
}

// Continuity and the pressure term with artificial viscosity, pair by pair over all pairs.
template <int Dim>
void expectAllPairsSum(const ParticleSet<Dim>& p, const CubicSpline<Dim>& kernel, int cellsPerRadius)
{
    PairSetup<Dim> model;
    model.viscosity = {0.0, 0.1, 0.0, 20.0, p.h, 0.01 * p.h * p.h};
    model.repulsiveWalls = false;
    const ArtificialViscosity viscosity = viscosityOf<ArtificialViscosity>(model.viscosity);
    const CellList<Dim> cells = cellsAround(p, kernel.radius(), cellsPerRadius);
    const RateFields<Dim> r = ratesOf<ArtificialViscosity>(p, cells, kernel, model);
    std::uint64_t pairs = 0; // every fluid particle's neighbours within the support
    for (std::size_t i = 0; i < p.fluidCount; ++i) {
        Vector<Dim> a = Vector<Dim>::Zero(), aScale = Vector<Dim>::Zero();
        double divergence = 0.0, divergenceScale = 0.0;
        for (std::size_t j = 0; j < p.size(); ++j) {
            const Vector<Dim> rij = p.position[i] - p.position[j];
            const double r2 = rij.squaredNorm(), distance = std::sqrt(r2);
            if (j == i || distance >= kernel.radius()) continue;
            ++pairs;
            const Vector<Dim> gradW = kernel.derivative(distance) / distance * rij;
            const Vector<Dim> vij = p.velocity[i] - p.velocity[j];
            const double term = p.mass[j] / p.density[j] * vij.dot(gradW);
            divergence += term;
            divergenceScale += std::fabs(term);
            const double pressure = p.pressure[i] / (p.density[i] * p.density[i]) +
                                    p.pressure[j] / (p.density[j] * p.density[j]) +
                                    viscosity.pi(p.density[i], p.density[j], vij.dot(rij), r2);
            a -= p.mass[j] * pressure * gradW;
            aScale += (p.mass[j] * pressure * gradW).cwiseAbs();
        }
        for (int d = 0; d < Dim; ++d)
            EXPECT_NEAR(r.acceleration[i][d], a[d], 1e-13 * aScale[d] + 1e-300) << "particle " << i << ", axis " << d;
        EXPECT_NEAR(r.densityRate[i], p.density[i] * divergence, 1e-13 * p.density[i] * divergenceScale + 1e-300)
            << "particle " << i;
    }
    EXPECT_EQ(r.fluidPairs, pairs) << "the pairs the loop counts for the log";
    EXPECT_GT(pairs, 10 * p.fluidCount) << "the test's particles have neighbours";
}

TEST(PairLoopTargets, RatesEqualTheSumOverAllPairs)
{
    const ParticleSet<2> p2 = particleSets::randomFluid<2>(400, 0.01, 11);
    expectAllPairsSum(p2, CubicSpline<2>(p2.h), 2);
    const ParticleSet<3> p3 = particleSets::randomFluid<3>(400, 0.01, 12);
    expectAllPairsSum(p3, CubicSpline<3>(p3.h), 1);
}

TEST(PairLoopTargets, MoreCandidatesThanOnePassHolds)
{
    // h four times the spacing: about 16 times the usual 44 candidates around each particle,
    // so the loop takes its candidates in three passes.
    ParticleSet<2> p = particleSets::randomFluid<2>(3000, 0.01, 13);
    p.h = 4.0 * 1.333 * p.dx;
    expectAllPairsSum(p, CubicSpline<2>(p.h), 2);
}

} // namespace
