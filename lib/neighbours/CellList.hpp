#pragma once
// Cell-linked list: the domain cut into cubic cells of the kernel support, particles sorted
// by cell with a counting sort (count, exclusive scan, scatter: O(N), no allocation after
// the first build). A neighbour query visits the 3^Dim cells around a point, each row of
// cells as one contiguous range.
#include "core/Vector.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

namespace marea {

template <int Dim>
class CellList {
public:
    CellList(const Vector<Dim>& lower, const Vector<Dim>& upper, double cellSize)
        : lower_(lower), invCell_(1.0 / cellSize)
    {
        cellCount_ = 1;
        for (int d = 0; d < Dim; ++d) {
            cells_[d] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil((upper[d] - lower[d]) * invCell_)));
            cellCount_ *= cells_[d];
        }
        cellStart_.assign(static_cast<std::size_t>(cellCount_) + 1, 0);
    }

    // Sorts the particles into cells; returns the index of the first particle outside the
    // grid, if any (the grid is left unusable then: the caller stops the run).
    std::optional<std::size_t> build(const std::vector<Vector<Dim>>& x)
    {
        const std::size_t n = x.size();
        cellOf_.resize(n);
        sorted_.resize(n);
        std::fill(cellStart_.begin(), cellStart_.end(), 0);
        for (std::size_t i = 0; i < n; ++i) {
            const auto c = cellIndex(x[i]);
            if (!c) return i;
            cellOf_[i] = *c;
            ++cellStart_[static_cast<std::size_t>(*c) + 1];
        }
        for (std::size_t c = 1; c < cellStart_.size(); ++c) cellStart_[c] += cellStart_[c - 1];
        fill_.assign(cellStart_.begin(), cellStart_.end() - 1);
        for (std::size_t i = 0; i < n; ++i) sorted_[fill_[static_cast<std::size_t>(cellOf_[i])]++] = static_cast<std::uint32_t>(i);
        return std::nullopt;
    }

    // Calls f(j) for every particle j in the cells adjacent to point (including itself).
    template <class F>
    void forEachCandidate(const Vector<Dim>& point, F&& f) const
    {
        std::int64_t c[Dim];
        for (int d = 0; d < Dim; ++d)
            c[d] = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((point[d] - lower_[d]) * invCell_)), 0, cells_[d] - 1);
        const std::int64_t x0 = std::max<std::int64_t>(c[0] - 1, 0);
        const std::int64_t x1 = std::min<std::int64_t>(c[0] + 1, cells_[0] - 1);
        auto visitRow = [&](std::int64_t rowOffset) {
            const std::uint32_t begin = cellStart_[static_cast<std::size_t>(rowOffset + x0)];
            const std::uint32_t end = cellStart_[static_cast<std::size_t>(rowOffset + x1 + 1)];
            for (std::uint32_t k = begin; k < end; ++k) f(static_cast<std::size_t>(sorted_[k]));
        };
        const std::int64_t y0 = std::max<std::int64_t>(c[1] - 1, 0), y1 = std::min<std::int64_t>(c[1] + 1, cells_[1] - 1);
        if constexpr (Dim == 2) {
            for (std::int64_t y = y0; y <= y1; ++y) visitRow(y * cells_[0]);
        } else {
            const std::int64_t z0 = std::max<std::int64_t>(c[2] - 1, 0), z1 = std::min<std::int64_t>(c[2] + 1, cells_[2] - 1);
            for (std::int64_t z = z0; z <= z1; ++z)
                for (std::int64_t y = y0; y <= y1; ++y) visitRow((z * cells_[1] + y) * cells_[0]);
        }
    }

    std::int64_t cellCount() const { return cellCount_; }

private:
    std::optional<std::int64_t> cellIndex(const Vector<Dim>& p) const
    {
        std::int64_t index = 0, stride = 1;
        for (int d = 0; d < Dim; ++d) {
            const double s = (p[d] - lower_[d]) * invCell_;
            if (!(s >= 0.0) || s >= static_cast<double>(cells_[d])) return std::nullopt; // also catches NaN
            index += static_cast<std::int64_t>(s) * stride;
            stride *= cells_[d];
        }
        return index;
    }

    Vector<Dim> lower_;
    double invCell_;
    std::int64_t cells_[Dim];
    std::int64_t cellCount_;
    std::vector<std::uint32_t> cellStart_, fill_, sorted_;
    std::vector<std::int64_t> cellOf_;
};

} // namespace marea
