#pragma once
// Which variant of the pair loop a run uses (sph/PairLoopTargets.hpp): the widest instruction set
// the machine offers, unless the environment variable MAREA_SIMD names one (baseline, avx2,
// avx512), for comparing them. The variants give the same results; only the speed differs.
#include <string>
#include <vector>

namespace marea {

enum class InstructionSet { baseline, avx2, avx512 };

// The instruction sets this machine can run, baseline first.
std::vector<InstructionSet> supportedInstructionSets();

// The one the pair loop uses: MAREA_SIMD if set (a name this machine cannot run, or an unknown
// one, is an error that says which it can), else the widest supported. Read once.
InstructionSet pairLoopInstructionSet();

// For tests and the benchmark: use isa from now on (it must be supported).
void usePairLoopInstructionSet(InstructionSet isa);

std::string nameOf(InstructionSet isa);
// The log's words, e.g. "AVX-512 (x86-64-v4), 4 lanes".
std::string describe(InstructionSet isa);

} // namespace marea
