// The split of particles over processes (parallel/Decomposition.hpp): the boxes tile space (every
// point has one owner), the weights balance within one particle (or one lattice column, which a
// cut never splits), the boxes do not depend on the particles' order, and the slabs of simple and
// hierarchical follow n and order. And the halo's box test keeps every neighbour (brute force).
#include "parallel/Decomposition.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace {

using marea::Box;
using marea::decompose;
using marea::ownerOf;
using marea::SplitMethod;
using marea::SplitRule;

struct Points {
    std::vector<double> xy, weights;
    std::size_t size() const { return weights.size(); }
    const double* at(std::size_t i) const { return xy.data() + 2 * i; }
};

// n random points in [0, 4) x [0, 2), fluid weight 1 and every fourth a wall of weight 0.25.
Points randomPoints(std::size_t n, unsigned seed)
{
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> x(0.0, 4.0), y(0.0, 2.0);
    Points p;
    for (std::size_t i = 0; i < n; ++i) {
        p.xy.push_back(x(random));
        p.xy.push_back(y(random));
        p.weights.push_back(i % 4 == 3 ? 0.25 : 1.0);
    }
    return p;
}

std::vector<double> loads(const Points& p, const std::vector<Box>& boxes)
{
    std::vector<double> load(boxes.size(), 0.0);
    for (std::size_t i = 0; i < p.size(); ++i)
        load[static_cast<std::size_t>(ownerOf(boxes, p.at(i), 2))] += p.weights[i];
    return load;
}

// Each point lies in exactly one box.
void expectTiling(const Points& p, const std::vector<Box>& boxes)
{
    for (std::size_t i = 0; i < p.size(); ++i) {
        int holders = 0;
        for (const Box& b : boxes) holders += b.contains(p.at(i), 2);
        ASSERT_EQ(holders, 1) << "point " << i;
    }
    // Points outside every particle's extent still have one owner (the outer faces are infinite).
    for (const double far : {-1e9, 1e9}) {
        const double x[2] = {far, -far};
        int holders = 0;
        for (const Box& b : boxes) holders += b.contains(x, 2);
        EXPECT_EQ(holders, 1);
    }
}

TEST(Decomposition, RcbTilesAndBalancesRandomWeightsWithinOneParticle)
{
    const Points p = randomPoints(5000, 7);
    const double total = std::accumulate(p.weights.begin(), p.weights.end(), 0.0);
    for (const int parts : {2, 3, 5, 8}) {
        const std::vector<Box> boxes = decompose(2, p.xy, p.weights, parts, {});
        ASSERT_EQ(boxes.size(), static_cast<std::size_t>(parts));
        expectTiling(p, boxes);
        // Each cut misses its target by at most half a particle's weight; the error adds up over
        // the log2(parts) levels of cuts.
        const double levels = std::ceil(std::log2(parts));
        for (const double load : loads(p, boxes)) EXPECT_NEAR(load, total / parts, levels) << parts << " parts";
    }
}

TEST(Decomposition, RcbNeverCutsALatticeColumnAndBalancesWithinOne)
{
    // A 100 x 200 lattice (the dam break's water at dx = 0.01): cuts fall between columns or rows.
    Points p;
    for (int i = 0; i < 100; ++i)
        for (int j = 0; j < 200; ++j) {
            p.xy.push_back(0.005 + 0.01 * i);
            p.xy.push_back(0.005 + 0.01 * j);
            p.weights.push_back(1.0);
        }
    const std::vector<Box> boxes = decompose(2, p.xy, p.weights, 3, {});
    expectTiling(p, boxes);
    // The first cut is across the longer side (y): 200 rows of 100 split 1 : 2 at row 67 (6700 below);
    // the upper part's 13300 in two along its longer side, y again: 66 and 67 rows.
    const std::vector<double> load = loads(p, boxes);
    EXPECT_DOUBLE_EQ(load[0], 6700.0);
    EXPECT_DOUBLE_EQ(load[1], 6600.0);
    EXPECT_DOUBLE_EQ(load[2], 6700.0);
    EXPECT_DOUBLE_EQ(boxes[0].upper[1], 0.67);
}

TEST(Decomposition, BoxesDoNotDependOnTheParticlesOrder)
{
    const Points p = randomPoints(3000, 11);
    std::vector<std::size_t> order(p.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::shuffle(order.begin(), order.end(), std::mt19937_64(3));
    Points shuffled;
    for (const std::size_t i : order) {
        shuffled.xy.insert(shuffled.xy.end(), p.at(i), p.at(i) + 2);
        shuffled.weights.push_back(p.weights[i]);
    }
    for (const SplitRule& rule : {SplitRule{}, SplitRule{SplitMethod::slabs, {2, 3}, {1, 0}}}) {
        const std::vector<Box> a = decompose(2, p.xy, p.weights, 6, rule);
        const std::vector<Box> b = decompose(2, shuffled.xy, shuffled.weights, 6, rule);
        for (std::size_t r = 0; r < a.size(); ++r) {
            EXPECT_EQ(a[r].lower, b[r].lower);
            EXPECT_EQ(a[r].upper, b[r].upper);
        }
    }
}

TEST(Decomposition, SlabsFollowTheCutsAndTheirOrder)
{
    const Points p = randomPoints(6000, 5);
    const double total = std::accumulate(p.weights.begin(), p.weights.end(), 0.0);
    // simple (order x then y): 3 slabs along x, each cut in 2 along y; process k = 2 i + j.
    const std::vector<Box> boxes = decompose(2, p.xy, p.weights, 6, {SplitMethod::slabs, {3, 2}, {0, 1}});
    expectTiling(p, boxes);
    for (const double load : loads(p, boxes)) EXPECT_NEAR(load, total / 6, 2.0);
    EXPECT_EQ(boxes[0].upper[0], boxes[1].upper[0]); // 0 and 1 share the first x slab
    EXPECT_LT(boxes[0].upper[1], 1e300);             // cut along y inside it
    EXPECT_EQ(boxes[0].upper[1], boxes[1].lower[1]);
    EXPECT_EQ(boxes[2].lower[0], boxes[0].upper[0]);
    // hierarchical with order yx: 2 slabs along y first, each in 3 along x.
    const std::vector<Box> yx = decompose(2, p.xy, p.weights, 6, {SplitMethod::slabs, {3, 2}, {1, 0}});
    expectTiling(p, yx);
    EXPECT_EQ(yx[0].upper[1], yx[2].upper[1]);
    EXPECT_EQ(yx[3].lower[1], yx[0].upper[1]);
}

TEST(Decomposition, HaloBoxTestKeepsEveryNeighbourOfTheOwnedParticles)
{
    // Brute force: every pair closer than the radius, across two processes, is seen by the owner of
    // one through the other's ghost (the box grown by the halo holds it).
    const Points p = randomPoints(2000, 13);
    const double radius = 0.1;
    const std::vector<Box> boxes = decompose(2, p.xy, p.weights, 4, {});
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = 0; j < p.size(); ++j) {
            const double dx = p.at(i)[0] - p.at(j)[0], dy = p.at(i)[1] - p.at(j)[1];
            if (dx * dx + dy * dy >= radius * radius) continue;
            const Box& ownerOfI = boxes[static_cast<std::size_t>(ownerOf(boxes, p.at(i), 2))];
            ASSERT_TRUE(ownerOfI.near(p.at(j), 2, radius)) << i << " " << j;
        }
}

} // namespace
