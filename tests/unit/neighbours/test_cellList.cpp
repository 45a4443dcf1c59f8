// The cell list finds exactly the neighbours a brute-force search finds, and sorts the
// particles cell by cell in index order on any thread count.
#include "neighbours/CellList.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>

using namespace marea;

template <int Dim>
void compareWithBruteForce(int cellsPerRadius = 1)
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

// The order of sortedIndices() (after Cabana's tstLinkedCellList, which checks its binning
// against the cell of each particle): cell by cell in the grid's order (axis 0 fastest), and
// within a cell by particle index; with empty and partly filled cells, on any thread count.
namespace {

// Particles placed inside known cells of a grid of cellSize over [0, cells[d] cellSize):
// `perCell[c]` particles in cell c (zero leaves it empty), each away from the cell's faces so
// its cell does not hang on round-off, in a shuffled index order.
template <int Dim>
struct Placed {
    std::vector<Vector<Dim>> x;
    std::vector<std::int64_t> cell; // of each particle
};

template <int Dim>
Placed<Dim> placeInCells(const std::array<int, Dim>& cells, double cellSize, const std::vector<int>& perCell,
                         unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> inside(0.05, 0.95);
    Placed<Dim> out;
    for (std::size_t c = 0; c < perCell.size(); ++c)
        for (int k = 0; k < perCell[c]; ++k) {
            Vector<Dim> p;
            for (int d = 0, rest = static_cast<int>(c); d < Dim; rest /= cells[d], ++d)
                p[d] = (rest % cells[d] + inside(rng)) * cellSize;
            out.x.push_back(p);
            out.cell.push_back(static_cast<std::int64_t>(c));
        }
    std::vector<std::size_t> order(out.x.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    Placed<Dim> shuffled;
    for (const std::size_t i : order) {
        shuffled.x.push_back(out.x[i]);
        shuffled.cell.push_back(out.cell[i]);
    }
    return shuffled;
}

// The expected order: indices sorted by (cell, index).
template <int Dim>
std::vector<std::uint32_t> expectedOrder(const Placed<Dim>& placed)
{
    std::vector<std::uint32_t> order(placed.x.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint32_t>(i);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return placed.cell[a] < placed.cell[b]; });
    return order;
}

// A random filling: about a third of the cells empty, the others with 1 to 6 particles.
std::vector<int> randomFilling(std::size_t cellCount, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> count(-3, 6);
    std::vector<int> perCell(cellCount);
    for (auto& n : perCell) n = std::max(count(rng), 0);
    return perCell;
}

// Runs f with n OpenMP threads, then restores the previous count.
template <class F>
void withThreads(int n, F&& f)
{
    const int before = omp_get_max_threads();
    omp_set_num_threads(n);
    EXPECT_EQ(omp_get_max_threads(), n);
    f();
    omp_set_num_threads(before);
}

} // namespace

TEST(CellList, SortedIndicesCellByCellThenByIndex2D)
{
    const std::array<int, 2> grid{13, 7};
    const double cellSize = 0.1;
    const auto placed = placeInCells<2>(grid, cellSize, randomFilling(13 * 7, 4), 8);
    for (const int cellsPerRadius : {1, 2}) {
        CellList<2> cells(Vector<2>::Zero(), Vector<2>(13 * cellSize, 7 * cellSize), cellsPerRadius * cellSize, {},
                          cellsPerRadius);
        ASSERT_EQ(cells.cellCount(), 13 * 7);
        ASSERT_FALSE(cells.build(placed.x));
        EXPECT_EQ(cells.sortedIndices(), expectedOrder(placed)) << cellsPerRadius << " cells per radius";
    }
}

TEST(CellList, SortedIndicesCellByCellThenByIndex3D)
{
    const std::array<int, 3> grid{5, 4, 6};
    const double cellSize = 0.25;
    const auto placed = placeInCells<3>(grid, cellSize, randomFilling(5 * 4 * 6, 9), 10);
    CellList<3> cells(Vector<3>::Zero(), Vector<3>(5, 4, 6) * cellSize, cellSize);
    ASSERT_EQ(cells.cellCount(), 5 * 4 * 6);
    ASSERT_FALSE(cells.build(placed.x));
    EXPECT_EQ(cells.sortedIndices(), expectedOrder(placed));
}

// Empty and partly filled grids: no particle at all, all in one corner cell, only the last
// cell, and a rebuild with fewer particles after a full one (the cell starts of the first
// build must not leak into the second).
TEST(CellList, EmptyAndPartlyFilledCells)
{
    const std::array<int, 2> grid{6, 5};
    const double cellSize = 0.2;
    CellList<2> cells(Vector<2>::Zero(), Vector<2>(6 * cellSize, 5 * cellSize), cellSize);
    ASSERT_FALSE(cells.build({}));
    EXPECT_TRUE(cells.sortedIndices().empty());
    int visited = 0;
    cells.forEachCandidate(Vector<2>(0.5, 0.5), [&](std::size_t, const Vector<2>&) { ++visited; });
    EXPECT_EQ(visited, 0) << "an empty grid has no candidates";

    auto check = [&](const std::vector<int>& perCell, unsigned seed) {
        const auto placed = placeInCells<2>(grid, cellSize, perCell, seed);
        ASSERT_FALSE(cells.build(placed.x));
        EXPECT_EQ(cells.sortedIndices(), expectedOrder(placed));
        // Every candidate of a point is in one of the 3 x 3 cells around it, and all of those
        // cells' particles are candidates, once each.
        for (std::size_t i = 0; i < placed.x.size(); ++i) {
            std::vector<std::size_t> found, expected;
            cells.forEachCandidate(placed.x[i], [&](std::size_t j, const Vector<2>&) { found.push_back(j); });
            const std::int64_t ci = placed.cell[i] % grid[0], cj = placed.cell[i] / grid[0];
            for (std::size_t j = 0; j < placed.x.size(); ++j) {
                const std::int64_t cx = placed.cell[j] % grid[0], cy = placed.cell[j] / grid[0];
                if (std::abs(cx - ci) <= 1 && std::abs(cy - cj) <= 1) expected.push_back(j);
            }
            std::sort(found.begin(), found.end());
            EXPECT_EQ(found, expected) << "particle " << i;
        }
    };
    std::vector<int> corner(30, 0), last(30, 0), full(30, 3), sparse(30, 0);
    corner[0] = 5;
    last[29] = 4;
    sparse[7] = 1;
    sparse[22] = 2;
    check(corner, 1);
    check(last, 2);
    check(full, 3);
    check(sparse, 4); // after the full build
}

// The cell of each particle is found in parallel and the cell starts are zeroed and summed on
// all threads: 1, 2 and 3 threads give the same order, bit for bit, on grids of more and
// fewer cells than threads times particles, and report the same (lowest) particle outside.
TEST(CellList, SameOrderOnOneTwoAndThreeThreads)
{
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> coordinate(0.0, 1.0);
    const std::vector<std::pair<double, std::int64_t>> grids{{0.013, 154 * 154}, {0.07, 29 * 29}, {0.9, 9}, {2.5, 1}};
    for (const auto& [radius, cellCount] : grids) {
        std::vector<Vector<2>> x(5000);
        for (auto& p : x) p = Vector<2>(coordinate(rng), coordinate(rng));
        std::vector<std::vector<std::uint32_t>> orders;
        for (const int threads : {1, 2, 3})
            withThreads(threads, [&] {
                CellList<2> cells(Vector<2>::Zero(), Vector<2>::Ones(), radius, {}, 2);
                ASSERT_EQ(cells.cellCount(), cellCount);
                ASSERT_FALSE(cells.build(x));
                orders.push_back(cells.sortedIndices());
            });
        ASSERT_EQ(orders.size(), 3u);
        EXPECT_EQ(orders[0], orders[1]) << "radius " << radius;
        EXPECT_EQ(orders[0], orders[2]) << "radius " << radius;
    }
    std::vector<Vector<2>> x(4000, Vector<2>(0.5, 0.5));
    x[3100] = Vector<2>(2.0, 0.5); // in the second thread's half
    x[1700] = Vector<2>(0.5, -1.0);
    for (const int threads : {1, 2})
        withThreads(threads, [&] {
            CellList<2> cells(Vector<2>::Zero(), Vector<2>::Ones(), 0.1);
            EXPECT_EQ(cells.build(x), std::optional<std::size_t>(1700)) << threads << " threads";
        });
}

// A window's builds share the cells among the threads too: evenly after the window changed (no
// counts yet), by the last build's counts while it stays. Every way gives the serial order.
TEST(CellList, WindowedBuildsSameOrderOnOneTwoAndThreeThreads)
{
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> coordinate(0.0, 1.0);
    std::vector<Vector<2>> x(6000);
    for (auto& p : x) p = Vector<2>(0.5 * coordinate(rng), coordinate(rng)); // the left half
    using Corner = std::array<std::int64_t, 2>;
    const std::pair<Corner, Corner> narrow{{0, 0}, {40, 76}}, wide{{0, 0}, {45, 76}};
    std::vector<std::vector<std::uint32_t>> orders;
    for (const int threads : {1, 2, 3})
        withThreads(threads, [&] {
            CellList<2> cells(Vector<2>::Zero(), Vector<2>::Ones(), 0.026, {}, 2);
            for (const auto& [lo, hi] : {narrow, narrow, wide, wide}) {
                cells.setWindow(lo, hi);
                ASSERT_FALSE(cells.build(x));
                orders.push_back(cells.sortedIndices());
            }
        });
    ASSERT_EQ(orders.size(), 12u);
    for (std::size_t k = 1; k < orders.size(); ++k) EXPECT_EQ(orders[k], orders[0]) << "build " << k;
}

// A process of a domain decomposition lists a window of the global grid holding its particles
// and their ghosts (every particle within the radius and more of its own): the neighbours of
// each of its own particles come in the serial list's order, by id, whatever the indices.
template <int Dim>
void windowGivesTheSerialOrder()
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> coordinate(0.0, 1.0);
    std::vector<Vector<Dim>> x(Dim == 2 ? 3000 : 4000);
    std::vector<std::int64_t> id(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        for (int d = 0; d < Dim; ++d) x[i][d] = coordinate(rng);
        id[i] = static_cast<std::int64_t>(i);
    }
    const double radius = 0.07;
    CellList<Dim> serial(Vector<Dim>::Zero(), Vector<Dim>::Ones(), radius, {}, 2);
    ASSERT_FALSE(serial.build(x, &id));
    // "Own" the particles with x < 0.4; keep those and every particle within 1.5 radii, reversed.
    std::vector<Vector<Dim>> local;
    std::vector<std::int64_t> localId;
    for (std::size_t k = x.size(); k-- > 0;)
        if (x[k][0] < 0.4 + 1.5 * radius) {
            local.push_back(x[k]);
            localId.push_back(id[k]);
        }
    CellList<Dim> windowed(Vector<Dim>::Zero(), Vector<Dim>::Ones(), radius, {}, 2);
    std::array<std::int64_t, Dim> first, last;
    first.fill(std::numeric_limits<std::int64_t>::max());
    last.fill(0);
    for (const auto& p : local)
        for (int d = 0; d < Dim; ++d) {
            first[static_cast<std::size_t>(d)] =
                std::min(first[static_cast<std::size_t>(d)], windowed.globalCell(p, d));
            last[static_cast<std::size_t>(d)] = std::max(last[static_cast<std::size_t>(d)], windowed.globalCell(p, d));
        }
    windowed.setWindow(first, last);
    ASSERT_LT(windowed.cellCount(), serial.cellCount());
    ASSERT_FALSE(windowed.build(local, &localId));
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (x[i][0] >= 0.4) continue;
        std::vector<std::int64_t> a, b;
        std::vector<double> ra, rb;
        serial.forEachNeighbour(x[i], [&](std::size_t j, const Vector<Dim>&, double r) {
            a.push_back(id[j]);
            ra.push_back(r);
        });
        windowed.forEachNeighbour(x[i], [&](std::size_t j, const Vector<Dim>&, double r) {
            b.push_back(localId[j]);
            rb.push_back(r);
        });
        ASSERT_EQ(a, b) << "particle " << i;
        ASSERT_EQ(ra, rb) << "particle " << i;
    }
}

TEST(CellList, WindowGivesTheSerialOrder2D)
{
    windowGivesTheSerialOrder<2>();
}
TEST(CellList, WindowGivesTheSerialOrder3D)
{
    windowGivesTheSerialOrder<3>();
}

// The first particles alone, selected from a list of all of them (selectFirst: the fluid, for the
// walls' queries), are met in the order, and at the distances, that the list of all of them gives,
// bit for bit: the same sums. With ids out of index order, periodic axes (shifts), and a window
// with the cells given (a process of a decomposition).
template <int Dim>
void firstParticlesInTheFullListsOrder(std::array<bool, Dim> periodic, bool windowed)
{
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> coordinate(0.0, 1.0);
    const std::size_t n = Dim == 2 ? 3000 : 6000, first = n * 3 / 5;
    std::vector<Vector<Dim>> x(n);
    for (auto& p : x)
        for (int d = 0; d < Dim; ++d) p[d] = coordinate(rng);
    // The last ones (walls) in a band along the lower end of the last axis, the others anywhere.
    for (std::size_t i = first; i < n; ++i) x[i][Dim - 1] *= 0.2;
    std::vector<std::int64_t> id(n);
    for (std::size_t i = 0; i < n; ++i) id[i] = static_cast<std::int64_t>(i);
    std::shuffle(id.begin(), id.end(), rng);
    const double radius = 0.09;
    CellList<Dim> all(Vector<Dim>::Zero(), Vector<Dim>::Ones(), radius, periodic, 2);
    CellList<Dim> some(Vector<Dim>::Zero(), Vector<Dim>::Ones(), radius, periodic, 2);
    const std::int64_t grid = all.cellCount();
    std::vector<std::array<std::int64_t, Dim>> cellOf(n);
    if (windowed) {
        // The particles squeezed into x < 0.5, and the window of their cells.
        for (auto& p : x) p[0] *= 0.5;
        std::array<std::int64_t, Dim> lo, hi;
        lo.fill(std::numeric_limits<std::int64_t>::max());
        hi.fill(0);
        for (std::size_t i = 0; i < n; ++i) {
            cellOf[i] = *all.cellOf(x[i]);
            for (std::size_t d = 0; d < static_cast<std::size_t>(Dim); ++d) {
                lo[d] = std::min(lo[d], cellOf[i][d]);
                hi[d] = std::max(hi[d], cellOf[i][d]);
            }
        }
        all.setWindow(lo, hi);
        ASSERT_LT(all.cellCount(), grid);
    }
    ASSERT_FALSE(all.build(x, &id, windowed ? &cellOf : nullptr));
    some.selectFirst(all, first);
    EXPECT_EQ(some.cellCount(), all.cellCount());
    ASSERT_EQ(some.sortedIndices().size(), first);
    struct Met {
        std::size_t j;
        Vector<Dim> rij;
        double r;
        bool operator==(const Met&) const = default;
    };
    std::size_t met = 0;
    for (std::size_t i = 0; i < n; i += 3) {
        std::vector<Met> expected, found;
        all.forEachNeighbour(x[i], [&](std::size_t j, const Vector<Dim>& rij, double r) {
            if (j < first) expected.push_back({j, rij, r});
        });
        some.forEachNeighbour(x[i], [&](std::size_t j, const Vector<Dim>& rij, double r) {
            found.push_back({j, rij, r});
        });
        ASSERT_TRUE(found == expected) << "particle " << i;
        met += found.size();
    }
    EXPECT_GT(met, n); // the queries did meet particles
}

TEST(CellList, FirstParticlesAloneInTheFullListsOrder2D)
{
    firstParticlesInTheFullListsOrder<2>({}, false);
    firstParticlesInTheFullListsOrder<2>({true, false}, false);
    firstParticlesInTheFullListsOrder<2>({}, true);
}
TEST(CellList, FirstParticlesAloneInTheFullListsOrder3D)
{
    firstParticlesInTheFullListsOrder<3>({}, false);
    firstParticlesInTheFullListsOrder<3>({true, true, false}, false);
    firstParticlesInTheFullListsOrder<3>({}, true);
}

// The selection is the same on 1, 2 and 3 threads, on grids of more and fewer cells than threads.
TEST(CellList, FirstParticlesAloneOnAnyThreadCount)
{
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> coordinate(0.0, 1.0);
    std::vector<Vector<2>> x(20000);
    for (auto& p : x) p = Vector<2>(coordinate(rng), coordinate(rng));
    for (const double radius : {0.02, 2.5}) {
        std::vector<std::vector<std::uint32_t>> orders;
        for (const int threads : {1, 2, 3})
            withThreads(threads, [&] {
                CellList<2> all(Vector<2>::Zero(), Vector<2>::Ones(), radius, {}, 2), some = all;
                ASSERT_FALSE(all.build(x));
                some.selectFirst(all, 12000);
                orders.push_back(some.sortedIndices());
            });
        ASSERT_EQ(orders.size(), 3u);
        EXPECT_EQ(orders[0], orders[1]);
        EXPECT_EQ(orders[0], orders[2]);
        EXPECT_EQ(orders[0].size(), 12000u);
        EXPECT_TRUE(std::all_of(orders[0].begin(), orders[0].end(), [](std::uint32_t i) { return i < 12000; }));
    }
}

TEST(CellList, FirstParticlesOfAnotherGridRefused)
{
    CellList<2> a(Vector<2>::Zero(), Vector<2>::Ones(), 0.1), b(Vector<2>::Zero(), Vector<2>::Ones(), 0.2);
    EXPECT_THROW(b.selectFirst(a, 0), std::invalid_argument);
}
