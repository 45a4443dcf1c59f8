// The cell list finds exactly the neighbours a brute-force search finds.
#include "neighbours/CellList.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace marea;

template <int Dim>
void compareWithBruteForce()
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> coordinate(0.0, 1.0);
    std::vector<Vector<Dim>> x(Dim == 2 ? 3000 : 4000);
    for (auto& p : x)
        for (int d = 0; d < Dim; ++d) p[d] = coordinate(rng);
    const double radius = 0.07;
    CellList<Dim> cells(Vector<Dim>::Zero(), Vector<Dim>::Ones(), radius);
    ASSERT_FALSE(cells.build(x));
    for (std::size_t i = 0; i < x.size(); i += 7) {
        std::vector<std::size_t> found, expected;
        cells.forEachCandidate(x[i], [&](std::size_t j) {
            if ((x[i] - x[j]).squaredNorm() < radius * radius) found.push_back(j);
        });
        for (std::size_t j = 0; j < x.size(); ++j)
            if ((x[i] - x[j]).squaredNorm() < radius * radius) expected.push_back(j);
        std::sort(found.begin(), found.end());
        ASSERT_EQ(found, expected) << "particle " << i;
    }
}

TEST(CellList, MatchesBruteForce2D) { compareWithBruteForce<2>(); }
TEST(CellList, MatchesBruteForce3D) { compareWithBruteForce<3>(); }

TEST(CellList, ReportsParticleOutsideAndNaN)
{
    std::vector<Vector<2>> x{{0.5, 0.5}, {1.5, 0.5}};
    CellList<2> cells(Vector<2>::Zero(), Vector<2>::Ones(), 0.1);
    EXPECT_EQ(cells.build(x), std::optional<std::size_t>(1));
    x[1] = Vector<2>(std::nan(""), 0.2);
    EXPECT_EQ(cells.build(x), std::optional<std::size_t>(1));
}
