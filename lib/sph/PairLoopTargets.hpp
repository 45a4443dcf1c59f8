#pragma once
// The pair loop compiled for each instruction set of x86-64 that changes its speed, chosen when the
// run starts (core/InstructionSet.hpp): one build runs on any x86-64 machine and uses the widest
// registers the machine has. Each variant inlines the whole loop body (flatten), so nothing that
// takes a Pack is called across instruction sets. Floating-point contraction is off in the whole
// build (no fused multiply-add), and the loop works on four lanes everywhere, so every variant
// gives the same result bit for bit (tests/unit/sph/test_pairLoopTargets.cpp).
#include "core/InstructionSet.hpp"
#include "core/ParallelFor.hpp"

#include <cstddef>

namespace marea {

template <class Loop>
[[gnu::flatten]] BlockSummary ratesOfBlockBaseline(const Loop& loop, std::size_t begin, std::size_t end)
{
    return loop.ratesOf(begin, end);
}

#if defined(__x86_64__)
template <class Loop>
[[gnu::target("arch=x86-64-v3"), gnu::flatten]] BlockSummary ratesOfBlockAvx2(const Loop& loop, std::size_t begin,
                                                                              std::size_t end)
{
    return loop.ratesOf(begin, end);
}

template <class Loop>
[[gnu::target("arch=x86-64-v4"), gnu::flatten]] BlockSummary ratesOfBlockAvx512(const Loop& loop, std::size_t begin,
                                                                                std::size_t end)
{
    return loop.ratesOf(begin, end);
}
#endif

// Fluid particles [begin, end) of loop (a detail::FluidPairLoop) with the variant for isa: their
// largest |a| and their pairs.
template <class Loop>
BlockSummary ratesOfBlock(InstructionSet isa, const Loop& loop, std::size_t begin, std::size_t end)
{
#if defined(__x86_64__)
    switch (isa) {
    case InstructionSet::avx512: return ratesOfBlockAvx512(loop, begin, end);
    case InstructionSet::avx2: return ratesOfBlockAvx2(loop, begin, end);
    case InstructionSet::baseline: break;
    }
#else
    (void)isa;
#endif
    return ratesOfBlockBaseline(loop, begin, end);
}

} // namespace marea
