// Reordering by cell: the fluid goes in the cell list's order, the walls stay, every field
// travels with its particle (matched here by id), and a second reorder right after the first
// changes nothing (the fluid is then in cell order already).
#include "neighbours/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "particles/Reordering.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>

using namespace marea;

namespace {

// nFluid fluid particles at random in the unit square and nWall walls along y = 0, every field
// a known function of the id (so a field that lost its particle shows), with or without the
// optional fields.
ParticleSet<2> labelled(std::size_t nFluid, std::size_t nWall, bool optionalFields, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    ParticleSet<2> p;
    for (std::size_t i = 0; i < nFluid + nWall; ++i) {
        const double k = static_cast<double>(i);
        const bool fluid = i < nFluid;
        p.position.push_back(fluid ? Vector<2>(unit(rng), unit(rng)) : Vector<2>(k / (nFluid + nWall), 0.0));
        p.velocity.emplace_back(k, -k);
        p.normal.emplace_back(fluid ? 0.0 : 1.0, k);
        p.mass.push_back(1.0 + k);
        p.density.push_back(1000.0 + k);
        p.pressure.push_back(-k);
        if (optionalFields) {
            p.temperature.push_back(20.0 + k);
            p.transportCorrection.emplace_back(2.0 * k, 3.0 * k);
        }
        p.id.push_back(static_cast<std::int64_t>(i));
        p.region.push_back(static_cast<std::int32_t>(i % 3));
    }
    p.fluidCount = nFluid;
    return p;
}

void expectLabelled(const ParticleSet<2>& p, const ParticleSet<2>& original)
{
    for (std::size_t i = 0; i < p.size(); ++i) {
        const auto k = static_cast<std::size_t>(p.id[i]);
        SCOPED_TRACE("place " + std::to_string(i) + ", id " + std::to_string(k));
        ASSERT_LT(k, original.size());
        EXPECT_EQ(p.position[i], original.position[k]);
        EXPECT_EQ(p.velocity[i], original.velocity[k]);
        EXPECT_EQ(p.normal[i], original.normal[k]);
        EXPECT_EQ(p.mass[i], original.mass[k]);
        EXPECT_EQ(p.density[i], original.density[k]);
        EXPECT_EQ(p.pressure[i], original.pressure[k]);
        EXPECT_EQ(p.region[i], original.region[k]);
        EXPECT_EQ(p.temperature.empty(), original.temperature.empty());
        if (!p.temperature.empty()) {
            EXPECT_EQ(p.temperature[i], original.temperature[k]);
        }
        if (!p.transportCorrection.empty()) {
            EXPECT_EQ(p.transportCorrection[i], original.transportCorrection[k]);
        }
    }
}

CellList<2> cellsOf(const ParticleSet<2>& p)
{
    CellList<2> cells(Vector<2>(-0.1, -0.1), Vector<2>(1.1, 1.1), 0.05);
    EXPECT_FALSE(cells.build(p.position));
    return cells;
}

} // namespace

TEST(Reordering, FluidInCellOrderWallsInPlaceFieldsWithTheirParticle)
{
    for (const bool optionalFields : {false, true}) {
        SCOPED_TRACE(optionalFields ? "with temperature and transport correction" : "without the optional fields");
        const auto original = labelled(3000, 200, optionalFields, 6);
        auto p = original;
        const auto cells = cellsOf(p);
        Reordering<2> reordering;
        const auto order = reordering.compute(cells, p.fluidCount, p.size());

        // The fluid in the cell list's order (its walls left out), then the walls as they were.
        std::vector<std::uint32_t> expected;
        for (const std::uint32_t k : cells.sortedIndices())
            if (k < p.fluidCount) expected.push_back(k);
        for (std::size_t k = p.fluidCount; k < p.size(); ++k) expected.push_back(static_cast<std::uint32_t>(k));
        ASSERT_EQ(order, expected);
        std::vector<std::uint32_t> sorted = order;
        std::sort(sorted.begin(), sorted.end());
        std::vector<std::uint32_t> identity(p.size());
        std::iota(identity.begin(), identity.end(), 0u);
        ASSERT_EQ(sorted, identity) << "a permutation";

        reordering.apply(p);
        for (std::size_t k = 0; k < p.size(); ++k) EXPECT_EQ(p.id[k], static_cast<std::int64_t>(order[k]));
        for (std::size_t k = p.fluidCount; k < p.size(); ++k) EXPECT_EQ(p.id[k], static_cast<std::int64_t>(k));
        EXPECT_NE(p.id, original.id) << "the order did change";
        expectLabelled(p, original);

        // Once in cell order, a reorder is the identity.
        const auto again = cellsOf(p);
        EXPECT_EQ(reordering.compute(again, p.fluidCount, p.size()), identity);
    }
}

TEST(Reordering, SameOnOneAndTwoThreads)
{
    const auto original = labelled(5000, 100, true, 8);
    std::vector<ParticleSet<2>> results;
    const int before = omp_get_max_threads();
    for (const int threads : {1, 2}) {
        omp_set_num_threads(threads);
        auto p = original;
        Reordering<2> reordering;
        reordering.compute(cellsOf(p), p.fluidCount, p.size());
        reordering.apply(p);
        // A second field of the rates' kind through the same (grown) scratch buffer.
        std::vector<double> extra(p.size());
        for (std::size_t i = 0; i < extra.size(); ++i) extra[i] = static_cast<double>(i);
        reordering.permute(extra);
        for (std::size_t i = 0; i < p.fluidCount; ++i) EXPECT_EQ(extra[i], static_cast<double>(p.id[i]));
        results.push_back(p);
    }
    omp_set_num_threads(before);
    EXPECT_EQ(results[0].id, results[1].id);
    expectLabelled(results[1], original);
}
