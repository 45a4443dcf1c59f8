#include "parallel/Decomposition.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace marea {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

struct Splitter {
    int dimension;
    const std::vector<double>& points;
    const std::vector<double>& weights;
    std::vector<Box> boxes;

    double coordinate(std::size_t i, int axis) const { return points[i * static_cast<std::size_t>(dimension) + axis]; }

    double weightOf(const std::vector<std::size_t>& set) const
    {
        double w = 0.0;
        for (const std::size_t i : set) w += weights[i];
        return w;
    }

    // Cuts set (sorted here along axis) at the weights wanted below each cut (increasing): the
    // cut between two distinct coordinates whose weight below is nearest each target. Returns
    // the cut values; the points at or above a cut go to the part above it.
    std::vector<double> cutsAlong(std::vector<std::size_t>& set, int axis, const std::vector<double>& targets,
                                  const Box& box) const
    {
        std::sort(set.begin(), set.end(), [&](std::size_t a, std::size_t b) {
            const double ca = coordinate(a, axis), cb = coordinate(b, axis);
            return ca < cb || (ca == cb && a < b);
        });
        // Weight below each boundary between distinct coordinates.
        std::vector<double> below, cutValue;
        double running = 0.0;
        for (std::size_t k = 0; k < set.size(); ++k) {
            running += weights[set[k]];
            if (k + 1 < set.size() && coordinate(set[k + 1], axis) > coordinate(set[k], axis)) {
                below.push_back(running);
                cutValue.push_back(0.5 * (coordinate(set[k], axis) + coordinate(set[k + 1], axis)));
            }
        }
        std::vector<double> cuts;
        const std::size_t a = static_cast<std::size_t>(axis);
        for (const double target : targets) {
            if (below.empty()) {
                // No two distinct coordinates: the cut goes through the middle of the box, or of
                // the points where the box is unbounded.
                const double lo = box.lower[a] == -infinity ? (set.empty() ? 0.0 : coordinate(set.front(), axis)) - 1.0
                                                            : box.lower[a];
                const double hi =
                    box.upper[a] == infinity ? (set.empty() ? 0.0 : coordinate(set.back(), axis)) + 1.0 : box.upper[a];
                cuts.push_back(0.5 * (lo + hi));
                continue;
            }
            std::size_t best = 0;
            for (std::size_t k = 1; k < below.size(); ++k)
                if (std::abs(below[k] - target) < std::abs(below[best] - target)) best = k;
            cuts.push_back(cutValue[best]);
        }
        // Cuts never run backwards (targets close together on one column).
        for (std::size_t k = 1; k < cuts.size(); ++k) cuts[k] = std::max(cuts[k], cuts[k - 1]);
        return cuts;
    }

    // The parts of set between consecutive cuts (set sorted along axis), with their boxes.
    void splitAt(const std::vector<std::size_t>& set, int axis, const std::vector<double>& cuts, const Box& box,
                 std::vector<std::vector<std::size_t>>& parts, std::vector<Box>& partBoxes) const
    {
        const std::size_t a = static_cast<std::size_t>(axis);
        parts.assign(cuts.size() + 1, {});
        partBoxes.assign(cuts.size() + 1, box);
        for (std::size_t k = 0; k < cuts.size(); ++k) {
            partBoxes[k].upper[a] = cuts[k];
            partBoxes[k + 1].lower[a] = cuts[k];
        }
        std::size_t part = 0;
        for (const std::size_t i : set) {
            while (part < cuts.size() && coordinate(i, axis) >= cuts[part]) ++part;
            parts[part].push_back(i);
        }
    }

    int longestAxis(const std::vector<std::size_t>& set, const Box& box) const
    {
        int best = 0;
        double longest = -1.0;
        for (int d = 0; d < dimension; ++d) {
            double lo = infinity, hi = -infinity;
            for (const std::size_t i : set) {
                lo = std::min(lo, coordinate(i, d));
                hi = std::max(hi, coordinate(i, d));
            }
            if (set.empty()) {
                lo = box.lower[static_cast<std::size_t>(d)];
                hi = box.upper[static_cast<std::size_t>(d)];
            }
            const double extent = hi - lo;
            if (extent > longest) {
                longest = extent;
                best = d;
            }
        }
        return best;
    }

    // rcb: boxes[first, first + parts) for set inside box.
    void bisect(std::vector<std::size_t> set, const Box& box, int first, int parts)
    {
        if (parts == 1) {
            boxes[static_cast<std::size_t>(first)] = box;
            return;
        }
        const int lowerParts = parts / 2;
        const int axis = longestAxis(set, box);
        const double target = weightOf(set) * lowerParts / parts;
        const std::vector<double> cuts = cutsAlong(set, axis, {target}, box);
        std::vector<std::vector<std::size_t>> halves;
        std::vector<Box> halfBoxes;
        splitAt(set, axis, cuts, box, halves, halfBoxes);
        set = {};
        bisect(std::move(halves[0]), halfBoxes[0], first, lowerParts);
        bisect(std::move(halves[1]), halfBoxes[1], first + lowerParts, parts - lowerParts);
    }

    // slabs: level `level` of the order cuts the set into cuts[order[level]] slabs of equal weight.
    void slab(std::vector<std::size_t> set, const Box& box, int first, std::size_t level, const SplitRule& rule)
    {
        if (level == rule.order.size()) {
            boxes[static_cast<std::size_t>(first)] = box;
            return;
        }
        const int axis = rule.order[level];
        const int count = rule.cuts[static_cast<std::size_t>(axis)];
        int inner = 1; // the boxes each slab holds
        for (std::size_t l = level + 1; l < rule.order.size(); ++l)
            inner *= rule.cuts[static_cast<std::size_t>(rule.order[l])];
        const double total = weightOf(set);
        std::vector<double> targets;
        for (int k = 1; k < count; ++k) targets.push_back(total * k / count);
        const std::vector<double> cuts = cutsAlong(set, axis, targets, box);
        std::vector<std::vector<std::size_t>> slabs;
        std::vector<Box> slabBoxes;
        splitAt(set, axis, cuts, box, slabs, slabBoxes);
        set = {};
        for (int k = 0; k < count; ++k)
            slab(std::move(slabs[static_cast<std::size_t>(k)]), slabBoxes[static_cast<std::size_t>(k)],
                 first + k * inner, level + 1, rule);
    }
};

} // namespace

std::vector<Box> decompose(int dimension, const std::vector<double>& points, const std::vector<double>& weights,
                           int parts, const SplitRule& rule)
{
    if (parts < 1) throw std::invalid_argument("decompose: at least one part");
    const std::size_t n = weights.size();
    if (points.size() != n * static_cast<std::size_t>(dimension))
        throw std::invalid_argument("decompose: one weight per point");
    Splitter s{dimension, points, weights, std::vector<Box>(static_cast<std::size_t>(parts))};
    Box all;
    all.lower.fill(-infinity);
    all.upper.fill(infinity);
    std::vector<std::size_t> set(n);
    std::iota(set.begin(), set.end(), std::size_t{0});
    if (rule.method == SplitMethod::rcb) {
        s.bisect(std::move(set), all, 0, parts);
    } else {
        int product = 1;
        for (const int c : rule.cuts) product *= c;
        if (product != parts || rule.order.size() != rule.cuts.size())
            throw std::invalid_argument("decompose: the slabs do not make the parts");
        s.slab(std::move(set), all, 0, 0, rule);
    }
    return std::move(s.boxes);
}

int ownerOf(const std::vector<Box>& boxes, const double* x, int dimension)
{
    for (std::size_t r = 0; r < boxes.size(); ++r)
        if (boxes[r].contains(x, dimension)) return static_cast<int>(r);
    // Only a coordinate that is not a number is in no box; the caller's checks name it.
    return 0;
}

} // namespace marea
