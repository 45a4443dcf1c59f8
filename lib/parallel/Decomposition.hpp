#pragma once
// The split of a case over processes: one axis-aligned box per process, the boxes tiling all of
// space (the outer faces lie at infinity, so every point has exactly one owner). Cuts are placed
// where the particles' weights balance: weighted recursive coordinate bisection (rcb: the longest
// side of the particles' extent halved by weight, the process count split as evenly as it goes),
// or slabs along each axis in turn (simple / hierarchical: n[axis] slabs of equal weight).
//
// A cut falls between two distinct coordinates, never through particles that share one (a
// lattice column), so the boxes depend only on the set of (position, weight), not on the order
// of the particles nor on how they are spread over the processes now: every process computes the
// same boxes from the same set. The weights balance within the weight of one such column.
#include <array>
#include <cstddef>
#include <vector>

namespace marea {

struct Box {
    std::array<double, 3> lower{}, upper{};

    // Half-open [lower, upper) on every axis, so neighbouring boxes share no point.
    bool contains(const double* x, int dimension) const
    {
        for (int d = 0; d < dimension; ++d)
            if (!(x[d] >= lower[static_cast<std::size_t>(d)] && x[d] < upper[static_cast<std::size_t>(d)]))
                return false;
        return true;
    }
    // Within `margin` of the box (the box grown by margin on every side, closed).
    bool near(const double* x, int dimension, double margin) const
    {
        for (int d = 0; d < dimension; ++d)
            if (!(x[d] >= lower[static_cast<std::size_t>(d)] - margin &&
                  x[d] <= upper[static_cast<std::size_t>(d)] + margin))
                return false;
        return true;
    }
};

enum class SplitMethod { rcb, slabs };

struct SplitRule {
    SplitMethod method = SplitMethod::rcb;
    std::vector<int> cuts;  // slabs: the number of slabs along each axis
    std::vector<int> order; // slabs: the axes in the order they are cut
};

// Boxes for `parts` processes from n points (dimension coordinates each, point after point) of
// the given weights.
std::vector<Box> decompose(int dimension, const std::vector<double>& points, const std::vector<double>& weights,
                           int parts, const SplitRule& rule);

// The process whose box holds x.
int ownerOf(const std::vector<Box>& boxes, const double* x, int dimension);

} // namespace marea
