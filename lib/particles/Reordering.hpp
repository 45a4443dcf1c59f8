#pragma once
// Reorders the particles so that neighbours are close in memory (docs/performance.md):
// the fluid in the order of the cells of the last neighbour search, the walls (which do not
// move) where they are. Ids travel with the particles, so output is unchanged but for the
// order of the points. The scratch buffer is kept, so a reorder allocates nothing once
// it has grown.
#include "neighbours/CellList.hpp"
#include "particles/ParticleSet.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>
#include <type_traits>
#include <vector>

namespace marea {

// A field as a flat array of scalars: a vector field is Dim doubles a particle, contiguous.
template <class T>
struct ScalarsOf {
    static_assert(std::is_arithmetic_v<T>);
    using type = T;
    static constexpr std::size_t count = 1;
    static T* data(std::vector<T>& values) { return values.data(); }
};
template <int D>
struct ScalarsOf<Vector<D>> {
    static_assert(sizeof(Vector<D>) == D * sizeof(double), "fixed-size vectors hold their doubles and nothing else");
    using type = double;
    static constexpr std::size_t count = D;
    static double* data(std::vector<Vector<D>>& values) { return values.empty() ? nullptr : values.front().data(); }
};

template <int Dim>
class Reordering {
public:
    // The new order: order()[k] is the old index of the particle that goes to place k.
    const std::vector<std::uint32_t>& compute(const CellList<Dim>& cells, std::size_t fluidCount, std::size_t total)
    {
        order_.clear();
        for (const std::uint32_t k : cells.sortedIndices())
            if (k < fluidCount) order_.push_back(k);
        for (std::size_t k = fluidCount; k < total; ++k) order_.push_back(static_cast<std::uint32_t>(k));
        fluidCount_ = fluidCount;
        return order_;
    }

    void apply(ParticleSet<Dim>& p)
    {
        forEachField(p, [&](auto& field) { permute(field); });
    }

    // Puts values[order()[k]] at place k for the fluid (the walls keep their places). One
    // byte buffer as large as the largest field (a vector) serves every field: 16 bytes a
    // fluid particle in 2D, where a buffer per element type would hold 36.
    template <class T>
    void permute(std::vector<T>& values)
    {
        if (values.empty()) return; // a field the run does not carry
        using Scalar = typename ScalarsOf<T>::type;
        constexpr std::size_t count = ScalarsOf<T>::count;
        const std::size_t n = fluidCount_;
        if (scratchBytes_ < n * sizeof(Vector<Dim>)) {
            scratchBytes_ = n * sizeof(Vector<Dim>);
            scratch_ = std::make_unique_for_overwrite<std::byte[]>(scratchBytes_);
        }
        // A new std::byte[] holds objects of any trivial type (C++20 implicit object creation).
        Scalar* const buffer = std::launder(reinterpret_cast<Scalar*>(scratch_.get()));
        Scalar* const data = ScalarsOf<T>::data(values);
        const std::uint32_t* const order = order_.data();
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(n); ++k)
            for (std::size_t c = 0; c < count; ++c)
                buffer[static_cast<std::size_t>(k) * count + c] = data[std::size_t{order[k]} * count + c];
        std::copy(buffer, buffer + n * count, data);
    }

private:
    std::vector<std::uint32_t> order_;
    std::size_t fluidCount_ = 0;
    std::unique_ptr<std::byte[]> scratch_;
    std::size_t scratchBytes_ = 0;
};

} // namespace marea
