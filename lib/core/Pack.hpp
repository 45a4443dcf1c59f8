#pragma once
// Four doubles handled as one value: the pair loop evaluates four neighbours of a particle at a
// time. A GCC/Clang vector type, so the code compiled for a machine's instruction set uses its
// registers (one AVX2 or AVX-512 register, or two SSE2 halves), while the four lanes, and so the
// order of every sum, stay the same on every machine (sph/PairLoopTargets.hpp).
//
// The models' pair functions are templates over the number type T, double or Pack, written with
// select() instead of branches, so one formula serves the scalar loops and the packed one; for a
// double select() is the plain conditional and the result is the same bit for bit.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace marea {

using Pack = double __attribute__((vector_size(32)));
using LanePack = long __attribute__((vector_size(32))); // integers, one per lane
using PackMask = decltype(Pack{} < Pack{});             // -1 (true) or 0 per lane
constexpr int packWidth = 4;

// The mask type of a number type: bool for double.
template <class T>
struct MaskOf {
    using type = PackMask;
};
template <>
struct MaskOf<double> {
    using type = bool;
};
template <class T>
using Mask = typename MaskOf<T>::type;

// Every function below is inlined: a Pack passed by value between functions compiled for
// different instruction sets would change its calling convention (-Wpsabi).

[[gnu::always_inline]] inline double select(bool mask, double a, double b)
{
    return mask ? a : b;
}
[[gnu::always_inline]] inline Pack select(PackMask mask, Pack a, Pack b)
{
    return mask ? a : b;
}

// A number of type T with every lane x.
template <class T>
[[gnu::always_inline]] inline T splat(double x)
{
    if constexpr (std::is_same_v<T, double>)
        return x;
    else
        return Pack{x, x, x, x};
}

// max(x, 0): the pieces of the spline kernels without a branch.
[[gnu::always_inline]] inline double positivePart(double x)
{
    return x > 0.0 ? x : 0.0;
}
[[gnu::always_inline]] inline Pack positivePart(Pack x)
{
    return x > 0.0 ? x : Pack{};
}

[[gnu::always_inline]] inline double squareRoot(double x)
{
    return std::sqrt(x);
}
[[gnu::always_inline]] inline Pack squareRoot(Pack x)
{
    Pack r;
    for (int l = 0; l < packWidth; ++l) r[l] = __builtin_sqrt(x[l]); // one vector instruction (-fno-math-errno)
    return r;
}

// f applied to each lane: for the functions without a vector instruction (exp, pow).
template <class F>
[[gnu::always_inline]] inline double eachLane(double x, F&& f)
{
    return f(x);
}
template <class F>
[[gnu::always_inline]] inline Pack eachLane(Pack x, F&& f)
{
    return Pack{f(x[0]), f(x[1]), f(x[2]), f(x[3])};
}

// Is the mask true in any lane?
[[gnu::always_inline]] inline bool anyLane(bool m)
{
    return m;
}
[[gnu::always_inline]] inline bool anyLane(PackMask m)
{
    return (m[0] | m[1] | m[2] | m[3]) != 0;
}

// The sum of the lanes, always in this order.
[[gnu::always_inline]] inline double laneSum(Pack a)
{
    return (a[0] + a[1]) + (a[2] + a[3]);
}

// Rows a, b, c, d become columns: afterwards a holds the first value of each row, b the second...
// (eight shuffles; on AVX registers unpack and a lane permute).
[[gnu::always_inline]] inline void transpose(Pack& a, Pack& b, Pack& c, Pack& d)
{
    using Order = long __attribute__((vector_size(32)));
    const Pack ab0 = __builtin_shuffle(a, b, Order{0, 4, 2, 6}); // a0 b0 a2 b2
    const Pack ab1 = __builtin_shuffle(a, b, Order{1, 5, 3, 7}); // a1 b1 a3 b3
    const Pack cd0 = __builtin_shuffle(c, d, Order{0, 4, 2, 6});
    const Pack cd1 = __builtin_shuffle(c, d, Order{1, 5, 3, 7});
    a = __builtin_shuffle(ab0, cd0, Order{0, 1, 4, 5}); // a0 b0 c0 d0
    b = __builtin_shuffle(ab1, cd1, Order{0, 1, 4, 5});
    c = __builtin_shuffle(ab0, cd0, Order{2, 3, 6, 7});
    d = __builtin_shuffle(ab1, cd1, Order{2, 3, 6, 7});
}

// Four consecutive values from memory (no alignment needed).
[[gnu::always_inline]] inline Pack loadPack(const double* p)
{
    Pack r;
    std::memcpy(&r, p, sizeof r);
    return r;
}
[[gnu::always_inline]] inline LanePack loadLanes(const std::uint32_t* p)
{
    using Lanes32 = std::uint32_t __attribute__((vector_size(16)));
    Lanes32 r;
    std::memcpy(&r, p, sizeof r);
    return __builtin_convertvector(r, LanePack);
}

} // namespace marea
