// The particle loops on 1, 2 and 3 threads: every index of the range visited exactly once and
// none outside it, and the maxima exact, wherever in the range (first, last, a partial block)
// the largest value lies.
#include "core/ParallelFor.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <mutex>
#include <set>
#include <utility>
#include <vector>

using namespace marea;

namespace {

// The thread count for one test; the one ctest sets (OMP_NUM_THREADS=1) is restored after.
class Threads {
public:
    explicit Threads(int n) : before_(omp_get_max_threads()) { omp_set_num_threads(n); }
    ~Threads() { omp_set_num_threads(before_); }
    Threads(const Threads&) = delete;
    Threads& operator=(const Threads&) = delete;

private:
    int before_;
};

// Visits of each index 0..size-1 of a loop over range, counted atomically: a second visit of an
// index, from whichever thread, shows.
template <class Loop>
std::vector<int> visitsOf(IndexRange range, std::size_t size, Loop&& loop)
{
    std::vector<std::atomic<int>> visits(size);
    loop(range, [&](std::size_t i) { visits.at(i).fetch_add(1, std::memory_order_relaxed); });
    std::vector<int> counts;
    for (const auto& v : visits) counts.push_back(v.load());
    return counts;
}

// 1 on [begin, end), 0 elsewhere.
std::vector<int> onceOn(IndexRange range, std::size_t size)
{
    std::vector<int> counts(size, 0);
    std::fill(counts.begin() + static_cast<std::ptrdiff_t>(range.begin),
              counts.begin() + static_cast<std::ptrdiff_t>(range.end), 1);
    return counts;
}

// Distinct values without order: the largest is where the test puts it.
double valueAt(std::size_t i)
{
    return static_cast<double>((i * 7919) % 1009) * 0.001;
}

} // namespace

TEST(ParallelFor, EveryIndexOnceOnOneToThreeThreads)
{
    const std::size_t size = 5000;
    for (int threads = 1; threads <= 3; ++threads) {
        const Threads use(threads);
        for (const IndexRange range : {IndexRange{0, size}, IndexRange{17, 4093}, IndexRange{100, 101}}) {
            EXPECT_EQ(visitsOf(range, size, [](IndexRange r, auto&& f) { parallelFor(r, f); }), onceOn(range, size))
                << threads << " threads, [" << range.begin << ", " << range.end << ")";
            EXPECT_EQ(visitsOf(range, size, [](IndexRange r, auto&& f) { parallelForDynamic(r, f); }),
                      onceOn(range, size))
                << threads << " threads, [" << range.begin << ", " << range.end << "), dynamic";
        }
        const IndexRange empty{40, 40};
        EXPECT_EQ(visitsOf(empty, size, [](IndexRange r, auto&& f) { parallelFor(r, f); }), onceOn(empty, size));
    }
}

TEST(ParallelFor, TheThreadsShareTheWork)
{
    // Equal blocks per thread: each of the three threads gets a block of its own, so the tests
    // above ran on as many threads as they asked for.
    const Threads use(3);
    std::mutex guard;
    std::set<int> workers;
    parallelFor(IndexRange{0, 3000}, [&](std::size_t) {
        const std::lock_guard<std::mutex> lock(guard);
        workers.insert(omp_get_thread_num());
    });
    EXPECT_EQ(workers, (std::set<int>{0, 1, 2}));
}

TEST(ParallelFor, MaxIsTheLargestValueExactly)
{
    const std::size_t size = 3001;
    for (int threads = 1; threads <= 3; ++threads) {
        const Threads use(threads);
        for (const std::size_t at : {std::size_t{20}, std::size_t{1500}, size - 1}) {
            const auto f = [&](std::size_t i) { return i == at ? 2.0 + 1e-15 : valueAt(i); };
            EXPECT_EQ(parallelMax(IndexRange{20, size}, f), 2.0 + 1e-15) << threads << " threads, largest at " << at;
        }
        // The largest value of the whole array lies outside the range: not counted.
        const auto outside = [](std::size_t i) { return i < 10 ? 5.0 : valueAt(i); };
        double expected = 0.0;
        for (std::size_t i = 10; i < size; ++i) expected = std::max(expected, valueAt(i));
        EXPECT_EQ(parallelMax(IndexRange{10, size}, outside), expected);
        EXPECT_EQ(parallelMax(IndexRange{8, 8}, outside), 0.0); // empty
    }
}

TEST(ParallelFor, MaxOverBlocksCutsTheRangeIntoBlocksOnceEach)
{
    // [3, 1003) in blocks of 64: 15 full blocks from 3 on, then [963, 1003).
    const IndexRange range{3, 1003};
    std::vector<std::pair<std::size_t, std::size_t>> expectedBlocks;
    for (std::size_t begin = 3; begin < 1003; begin += 64)
        expectedBlocks.emplace_back(begin, std::min(begin + 64, std::size_t{1003}));
    ASSERT_EQ(expectedBlocks.size(), 16u);
    ASSERT_EQ(expectedBlocks.back(), (std::pair<std::size_t, std::size_t>{963, 1003}));
    for (int threads = 1; threads <= 3; ++threads) {
        const Threads use(threads);
        for (const std::size_t at : {std::size_t{3}, std::size_t{500}, std::size_t{1002}}) {
            std::mutex guard;
            std::vector<std::pair<std::size_t, std::size_t>> blocks;
            const BlockSummary summary = parallelSummaryOverBlocks(range, 64, [&](std::size_t begin, std::size_t end) {
                {
                    const std::lock_guard<std::mutex> lock(guard);
                    blocks.emplace_back(begin, end);
                }
                double m = 0.0;
                for (std::size_t i = begin; i < end; ++i) m = std::max(m, i == at ? 7.25 : valueAt(i));
                return BlockSummary{m, end - begin};
            });
            std::sort(blocks.begin(), blocks.end());
            EXPECT_EQ(blocks, expectedBlocks) << threads << " threads";
            EXPECT_EQ(summary.largest, 7.25) << threads << " threads, largest at " << at;
            EXPECT_EQ(summary.count, 1000u) << threads << " threads: every index counted once";
        }
        const BlockSummary none = parallelSummaryOverBlocks(IndexRange{5, 5}, 64, [](std::size_t, std::size_t) {
            return BlockSummary{1.0, 1};
        });
        EXPECT_EQ(none.largest, 0.0);
        EXPECT_EQ(none.count, 0u);
    }
}
