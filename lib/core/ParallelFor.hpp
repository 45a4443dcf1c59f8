#pragma once
// Where the solver's loops over particles meet the threads: OpenMP serves them today; a GPU
// backend (Kokkos, SYCL) replaces these bodies. (The cell list's build and the reordering's
// permutation keep OpenMP pragmas of their own.) Each particle's work is independent
// (it gathers its own sums), so any schedule gives the same result bit for bit.
#include "core/IndexRange.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace marea {

// f(i) for every i of range, in equal blocks per thread (uniform work per index).
template <class F>
void parallelFor(IndexRange range, F&& f)
{
    const std::ptrdiff_t begin = static_cast<std::ptrdiff_t>(range.begin);
    const std::ptrdiff_t end = static_cast<std::ptrdiff_t>(range.end);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = begin; i < end; ++i) f(static_cast<std::size_t>(i));
}

// f(i) for every i of range, handed out in chunks (work per index varies: neighbour loops).
template <class F>
void parallelForDynamic(IndexRange range, F&& f)
{
    const std::ptrdiff_t begin = static_cast<std::ptrdiff_t>(range.begin);
    const std::ptrdiff_t end = static_cast<std::ptrdiff_t>(range.end);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::ptrdiff_t i = begin; i < end; ++i) f(static_cast<std::size_t>(i));
}

// The largest f(i) over range (0 when empty), in equal blocks per thread.
template <class F>
double parallelMax(IndexRange range, F&& f)
{
    const std::ptrdiff_t begin = static_cast<std::ptrdiff_t>(range.begin);
    const std::ptrdiff_t end = static_cast<std::ptrdiff_t>(range.end);
    double largest = 0.0;
#pragma omp parallel for schedule(static) reduction(max : largest)
    for (std::ptrdiff_t i = begin; i < end; ++i) largest = std::max(largest, f(static_cast<std::size_t>(i)));
    return largest;
}

// What a loop that works a block at a time reports: the largest of a value over its blocks, and a
// count summed over them (both exact, so the same for any thread count).
struct BlockSummary {
    double largest = 0.0;
    std::uint64_t count = 0;
};

// The largest and the summed count of f(begin, end) over blocks [begin, end) of range (zeros when
// empty): for loops that work a block at a time (the pair loop's instruction-set variants). Guided:
// each thread takes long runs of consecutive blocks first, then shorter ones to even out the end,
// so that each core streams through its own part of the particles' data; blocks handed out one at
// a time alternate between the threads and each core reads nearly all of it (2D dam break, 100k, 2
// threads: 5.0 M particle-steps/s against 4.5 M, docs/performance.md).
template <class F>
BlockSummary parallelSummaryOverBlocks(IndexRange range, std::size_t block, F&& f)
{
    const std::ptrdiff_t blocks = static_cast<std::ptrdiff_t>((range.size() + block - 1) / block);
    double largest = 0.0;
    std::uint64_t count = 0;
#pragma omp parallel for schedule(guided) reduction(max : largest) reduction(+ : count)
    for (std::ptrdiff_t b = 0; b < blocks; ++b) {
        const std::size_t begin = range.begin + static_cast<std::size_t>(b) * block;
        const BlockSummary s = f(begin, std::min(begin + block, range.end));
        largest = std::max(largest, s.largest);
        count += s.count;
    }
    return {largest, count};
}

} // namespace marea
