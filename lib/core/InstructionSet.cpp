#include "core/InstructionSet.hpp"

#include <fmt/format.h>

#include <atomic>
#include <cstdlib>
#include <stdexcept>

namespace marea {

namespace {

std::atomic<int> chosen{-1}; // -1: not decided yet

InstructionSet fromEnvironment()
{
    const std::vector<InstructionSet> supported = supportedInstructionSets();
    const char* requested = std::getenv("MAREA_SIMD");
    if (!requested || !*requested) return supported.back();
    std::string names;
    for (const InstructionSet isa : supported) {
        if (nameOf(isa) == requested) return isa;
        names += (names.empty() ? "" : ", ") + nameOf(isa);
    }
    throw std::runtime_error(fmt::format("environment variable MAREA_SIMD={}: this machine runs {} (or unset "
                                         "MAREA_SIMD to use the widest)",
                                         requested, names));
}

} // namespace

std::vector<InstructionSet> supportedInstructionSets()
{
    std::vector<InstructionSet> sets{InstructionSet::baseline};
#if defined(__x86_64__)
    __builtin_cpu_init();
    if (__builtin_cpu_supports("x86-64-v3")) sets.push_back(InstructionSet::avx2);
    if (__builtin_cpu_supports("x86-64-v4")) sets.push_back(InstructionSet::avx512);
#endif
    return sets;
}

InstructionSet pairLoopInstructionSet()
{
    int isa = chosen.load(std::memory_order_relaxed);
    if (isa < 0) {
        isa = static_cast<int>(fromEnvironment());
        chosen.store(isa, std::memory_order_relaxed);
    }
    return static_cast<InstructionSet>(isa);
}

void usePairLoopInstructionSet(InstructionSet isa)
{
    for (const InstructionSet s : supportedInstructionSets())
        if (s == isa) {
            chosen.store(static_cast<int>(isa), std::memory_order_relaxed);
            return;
        }
    throw std::invalid_argument(fmt::format("this machine cannot run the {} pair loop", nameOf(isa)));
}

std::string nameOf(InstructionSet isa)
{
    switch (isa) {
    case InstructionSet::avx512: return "avx512";
    case InstructionSet::avx2: return "avx2";
    case InstructionSet::baseline: break;
    }
    return "baseline";
}

std::string describe(InstructionSet isa)
{
    switch (isa) {
    case InstructionSet::avx512: return "AVX-512 (x86-64-v4), 4 lanes";
    case InstructionSet::avx2: return "AVX2 (x86-64-v3), 4 lanes";
    case InstructionSet::baseline: break;
    }
    return "baseline (SSE2), 4 lanes";
}

} // namespace marea
