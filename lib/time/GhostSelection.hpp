#pragma once
// Which particles a process of a domain decomposition copies to which (the ghosts), and the
// periodic images among them: for the solver (time/SimulationParallel.cpp) and decomposeCase.
// A particle goes to every other process whose part of the domain (its box cut to the domain)
// lies within the halo of it; along a periodic axis its images x +- L too, to any process, the
// owner itself included.
#include "neighbours/CellList.hpp"
#include "parallel/Decomposition.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace marea {

// The skin of the processes' halo beyond the kernel radius, for smoothing length h: the ghosts
// chosen serve until some particle has moved half of it, so a wider skin means more ghosts but
// fewer choices. With h a particle may move h/4 before the next step chooses again, and the step
// after has another h/4 (a step moves a particle by about maxCo h |v| / c0, a few hundredths of h).
inline double haloSkin(double h)
{
    return h;
}

// A periodic image: the shift of each axis in periods (-1, 0, 1), coded in one byte for the halo
// (0: no shift; else 1 + the shifts as base-3 digits).
template <int Dim>
struct PeriodicImage {
    std::array<int, Dim> shift{};

    std::uint8_t code() const
    {
        int c = 0, weight = 1;
        bool any = false;
        for (int d = 0; d < Dim; ++d) {
            c += (shift[static_cast<std::size_t>(d)] + 1) * weight;
            weight *= 3;
            any = any || shift[static_cast<std::size_t>(d)] != 0;
        }
        return any ? static_cast<std::uint8_t>(1 + c) : 0;
    }
    static PeriodicImage of(std::uint8_t code)
    {
        PeriodicImage m;
        int c = code - 1;
        for (int d = 0; d < Dim; ++d) {
            m.shift[static_cast<std::size_t>(d)] = c % 3 - 1;
            c /= 3;
        }
        return m;
    }
    // x moved by the shift as the serial cell list's query moves a neighbour: x + (+-period).
    Vector<Dim> moved(Vector<Dim> x, const CellList<Dim>& cells) const
    {
        for (int d = 0; d < Dim; ++d)
            if (const int k = shift[static_cast<std::size_t>(d)])
                x[d] = x[d] + (k > 0 ? cells.period(d) : -cells.period(d));
        return x;
    }
};

// Every image of a point along the periodic axes (the point itself first).
template <int Dim>
std::vector<PeriodicImage<Dim>> periodicImages(const CellList<Dim>& cells)
{
    std::vector<PeriodicImage<Dim>> images(1);
    for (int d = 0; d < Dim; ++d) {
        if (!cells.isPeriodic(d)) continue;
        const std::size_t n = images.size();
        for (const int k : {-1, 1})
            for (std::size_t m = 0; m < n; ++m) {
                PeriodicImage<Dim> image = images[m];
                image.shift[static_cast<std::size_t>(d)] = k;
                images.push_back(image);
            }
    }
    return images;
}

template <int Dim>
class GhostSelection {
public:
    GhostSelection(const std::vector<Box>& boxes, const Vector<Dim>& domainMin, const Vector<Dim>& domainMax,
                   const CellList<Dim>& cells, double halo)
        : parts_(boxes), images_(periodicImages(cells)), cells_(cells), halo_(halo)
    {
        for (Box& b : parts_)
            for (int d = 0; d < Dim; ++d) {
                const std::size_t k = static_cast<std::size_t>(d);
                b.lower[k] = std::max(b.lower[k], domainMin[d]);
                b.upper[k] = std::min(b.upper[k], domainMax[d]);
            }
    }

    // f(process, imageCode) for each copy of a particle at x owned by `owner`.
    template <class F>
    void forEachCopy(const Vector<Dim>& x, int owner, F&& f) const
    {
        for (const PeriodicImage<Dim>& image : images_) {
            const Vector<Dim> y = image.moved(x, cells_);
            const std::uint8_t code = image.code();
            for (std::size_t r = 0; r < parts_.size(); ++r)
                if ((code != 0 || static_cast<int>(r) != owner) && parts_[r].near(y.data(), Dim, halo_))
                    f(static_cast<int>(r), code);
        }
    }

private:
    std::vector<Box> parts_;
    std::vector<PeriodicImage<Dim>> images_;
    const CellList<Dim>& cells_;
    double halo_;
};

} // namespace marea
