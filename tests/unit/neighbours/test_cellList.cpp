// The cell list finds exactly the neighbours a brute-force search finds.
#include "neighbours/CellList.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace marea;

template <int Dim> void compareWithBruteForce(int cellsPerRadius = 1)
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> coordinate(0.0, 1.0);
    std::vector<Vector<Dim>> x(Dim == 2 ? 3000 : 4000);
    for (auto& p : x)
        for (int d = 0; d < Dim; ++d) p[d] = coordinate(rng);
    const double radius = 0.07;
    CellList<Dim> cells(Vector<Dim>::Zero(), Vector<Dim>::Ones(), radius, {}, cellsPerRadius);
    ASSERT_FALSE(cells.build(x));
    for (std::size_t i = 0; i < x.size(); i += 7) {
        std::vector<std::size_t> found, expected;
        cells.forEachCandidate(x[i], [&](std::size_t j, const Vector<Dim>&) {
            if ((x[i] - x[j]).squaredNorm() < radius * radius) found.push_back(j);
        });
        for (std::size_t j = 0; j < x.size(); ++j)
            if ((x[i] - x[j]).squaredNorm() < radius * radius) expected.push_back(j);
        std::sort(found.begin(), found.end());
        ASSERT_EQ(found, expected) << "particle " << i;
    }
}

TEST(CellList, MatchesBruteForce2D)
{
    compareWithBruteForce<2>();
}
TEST(CellList, MatchesBruteForceWithTwoCellsPerRadius2D)
{
    compareWithBruteForce<2>(2);
}
TEST(CellList, MatchesBruteForceWithTwoCellsPerRadius3D)
{
    compareWithBruteForce<3>(2);
}
TEST(CellList, MatchesBruteForce3D)
{
    compareWithBruteForce<3>();
}

TEST(CellList, ReportsParticleOutsideAndNaN)
{
    std::vector<Vector<2>> x{{0.5, 0.5}, {1.5, 0.5}};
    CellList<2> cells(Vector<2>::Zero(), Vector<2>::Ones(), 0.1);
    EXPECT_EQ(cells.build(x), std::optional<std::size_t>(1));
    x[1] = Vector<2>(std::nan(""), 0.2);
    EXPECT_EQ(cells.build(x), std::optional<std::size_t>(1));
}

// Along a periodic axis the query finds the images across the period, with the shift that
// brings them next to the point: the same pairs and distances as a minimum-image search.
TEST(CellList, PeriodicMatchesMinimumImage)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> coordinate(0.0, 1.0);
    std::vector<Vector<2>> x(2000);
    for (auto& p : x) p = Vector<2>(coordinate(rng), 0.5 * coordinate(rng));
    const double radius = 0.09;
    CellList<2> cells(Vector<2>(0.0, 0.0), Vector<2>(1.0, 0.5), radius, {true, false}, 2);
    ASSERT_FALSE(cells.build(x));
    for (std::size_t i = 0; i < x.size(); i += 5) {
        std::vector<std::pair<std::size_t, double>> found, expected;
        cells.forEachCandidate(x[i], [&](std::size_t j, const Vector<2>& shift) {
            const double r = (x[i] - (x[j] + shift)).norm();
            if (r < radius) found.emplace_back(j, r);
        });
        for (std::size_t j = 0; j < x.size(); ++j) {
            Vector<2> d = x[i] - x[j];
            d[0] -= std::round(d[0]);
            if (d.norm() < radius) expected.emplace_back(j, d.norm());
        }
        std::sort(found.begin(), found.end());
        std::sort(expected.begin(), expected.end());
        ASSERT_EQ(found.size(), expected.size()) << "particle " << i;
        for (std::size_t k = 0; k < found.size(); ++k) {
            EXPECT_EQ(found[k].first, expected[k].first);
            EXPECT_NEAR(found[k].second, expected[k].second, 1e-12);
        }
    }
    Vector<2> outside(1.25, 0.2);
    cells.wrap(outside);
    EXPECT_NEAR(outside[0], 0.25, 1e-15);
}
