#pragma once
// A tank of water at rest, made by hand as genParticles makes one, for the tests of the
// free-surface and wall function objects: the fluid on the lattice filling [0, L] x [0, H]
// (x [0, L] in 3-D: cells of side dx, the first centre dx/2 in), density rho0, volume dx^Dim,
// pressure rho0 g (H - y); the walls as lib/geometry/WallParticles.cpp places them, lattice
// rows of cells behind the chosen sides of a box (boxLatticeWalls) or, in 2-D, one row of
// particles dx/2 apart on the sides (boxWalls, layers 0), each with its unit normal into the box.
#include "functionObjects/FunctionObject.hpp"
#include "particles/ParticleSet.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace marea::testing {

struct Water {
    double rho0 = 1000.0, g = 9.81;
    double dx = 0.005; // 5 mm
    double H = 0.1;    // 20 rows
    double L = 0.2;    // 40 columns
    double hdx = 1.333;
};

// The fluid alone, region 0 "water"; up is the last axis.
template <int Dim>
ParticleSet<Dim> waterColumn(const Water& w)
{
    ParticleSet<Dim> p;
    p.regions = {{"water", ParticleKind::fluid, RegionPlacement::lattice}};
    const long across = std::lround(w.L / w.dx), up = std::lround(w.H / w.dx);
    std::array<long, 3> i{0, 0, 0};
    const long second = Dim == 3 ? across : up;
    const long third = Dim == 3 ? up : 1;
    for (i[2] = 0; i[2] < third; ++i[2])
        for (i[1] = 0; i[1] < second; ++i[1])
            for (i[0] = 0; i[0] < across; ++i[0]) {
                Vector<Dim> x;
                for (int d = 0; d < Dim; ++d) x[d] = (static_cast<double>(i[static_cast<std::size_t>(d)]) + 0.5) * w.dx;
                p.position.push_back(x);
            }
    p.fluidCount = p.position.size();
    const std::size_t n = p.size();
    p.velocity.assign(n, Vector<Dim>::Zero());
    p.normal.assign(n, Vector<Dim>::Zero());
    p.mass.assign(n, w.rho0 * std::pow(w.dx, Dim));
    p.density.assign(n, w.rho0);
    p.pressure.resize(n);
    for (std::size_t k = 0; k < n; ++k) p.pressure[k] = w.rho0 * w.g * (w.H - p.position[k][Dim - 1]);
    p.region.assign(n, 0);
    p.id.resize(n);
    for (std::size_t k = 0; k < n; ++k) p.id[k] = static_cast<std::int64_t>(k);
    p.dx = w.dx;
    p.h = w.hdx * w.dx;
    return p;
}

// A lone fluid particle (a droplet) at x, at rest and at the rest density, before the walls.
template <int Dim>
void addDroplet(ParticleSet<Dim>& p, const Vector<Dim>& x)
{
    const auto at = static_cast<std::ptrdiff_t>(p.fluidCount);
    p.position.insert(p.position.begin() + at, x);
    p.velocity.insert(p.velocity.begin() + at, Vector<Dim>::Zero());
    p.normal.insert(p.normal.begin() + at, Vector<Dim>::Zero());
    p.mass.insert(p.mass.begin() + at, p.mass.front());
    p.density.insert(p.density.begin() + at, p.density.front());
    p.pressure.insert(p.pressure.begin() + at, 0.0);
    p.region.insert(p.region.begin() + at, 0);
    p.id.insert(p.id.begin() + at, static_cast<std::int64_t>(p.id.size()));
    ++p.fluidCount;
}

// Appends the wall particles (positions, normals into the box) of a new region.
template <int Dim>
void addWall(ParticleSet<Dim>& p, const std::string& name, RegionPlacement placement, const std::vector<Vector<Dim>>& x,
             const std::vector<Vector<Dim>>& n, double mass)
{
    const auto region = static_cast<std::int32_t>(p.regions.size());
    p.regions.push_back({name, ParticleKind::wall, placement});
    for (std::size_t k = 0; k < x.size(); ++k) {
        p.position.push_back(x[k]);
        p.normal.push_back(n[k]);
        p.velocity.push_back(Vector<Dim>::Zero());
        p.mass.push_back(mass);
        p.density.push_back(p.density.front());
        p.pressure.push_back(0.0);
        p.region.push_back(region);
        p.id.push_back(static_cast<std::int64_t>(p.id.size()));
    }
}

// sides: {-x, +x, -y, +y (, -z, +z)} as particleDict's sides; layers rows of lattice cells
// behind them, corners included, each normal toward the nearest point of the box.
template <int Dim>
void addLatticeWall(ParticleSet<Dim>& p, const std::string& name, const Vector<Dim>& lo, const Vector<Dim>& hi,
                    const std::array<bool, 2 * Dim>& sides, int layers = 3)
{
    const double dx = p.dx;
    std::array<long, 3> first{0, 0, 0}, last{0, 0, 0};
    for (int a = 0; a < Dim; ++a) {
        const long inside = std::max(1L, std::lround((hi[a] - lo[a]) / dx));
        first[static_cast<std::size_t>(a)] = sides[static_cast<std::size_t>(2 * a)] ? -layers : 0;
        last[static_cast<std::size_t>(a)] = inside - 1 + (sides[static_cast<std::size_t>(2 * a + 1)] ? layers : 0);
    }
    std::vector<Vector<Dim>> x, n;
    std::array<long, 3> i{0, 0, 0};
    for (i[2] = first[2]; i[2] <= last[2]; ++i[2])
        for (i[1] = first[1]; i[1] <= last[1]; ++i[1])
            for (i[0] = first[0]; i[0] <= last[0]; ++i[0]) {
                Vector<Dim> c, nearest;
                for (int a = 0; a < Dim; ++a) {
                    c[a] = lo[a] + (static_cast<double>(i[static_cast<std::size_t>(a)]) + 0.5) * dx;
                    nearest[a] = std::clamp(c[a], lo[a], hi[a]);
                }
                if (c == nearest) continue; // inside the box
                x.push_back(c);
                n.push_back((nearest - c).normalized());
            }
    addWall<Dim>(p, name, RegionPlacement::lattice, x, n, p.mass.front());
}

// One row of particles dx/2 apart on the chosen sides {left, right, bottom, top} of a 2-D box,
// a corner shared by two sides once, with the normalised sum of their normals.
inline void addSurfaceWall(ParticleSet<2>& p, const std::string& name, const Vector<2>& lo, const Vector<2>& hi,
                           const std::array<bool, 4>& sides)
{
    const double dp = 0.5 * p.dx;
    std::map<std::pair<long, long>, std::pair<Vector<2>, Vector<2>>> points; // merged by position
    for (int a = 0; a < 2; ++a)
        for (int side = 0; side < 2; ++side) {
            if (!sides[static_cast<std::size_t>(2 * a + side)]) continue;
            const int b = 1 - a;
            const long steps = std::lround((hi[b] - lo[b]) / dp);
            for (long k = 0; k <= steps; ++k) {
                Vector<2> x;
                x[a] = side == 0 ? lo[a] : hi[a];
                x[b] = lo[b] + (hi[b] - lo[b]) * static_cast<double>(k) / static_cast<double>(steps);
                Vector<2> normal = Vector<2>::Zero();
                normal[a] = side == 0 ? 1.0 : -1.0;
                const std::pair<long, long> key{std::lround(x[0] / (1e-3 * dp)), std::lround(x[1] / (1e-3 * dp))};
                const auto [entry, added] = points.try_emplace(key, x, normal);
                if (!added) entry->second.second += normal;
            }
        }
    std::vector<Vector<2>> x, n;
    for (const auto& [key, entry] : points) {
        x.push_back(entry.first);
        n.push_back(entry.second.normalized());
    }
    addWall<2>(p, name, RegionPlacement::surface, x, n, p.density.front() * dp * p.dx);
}

// The function objects' view of a tank's case: its regions, the cubic spline, gravity down the
// last axis, the rest pressure 0.
template <int Dim>
FunctionObjectCase onTank(const ParticleSet<Dim>& p)
{
    std::vector<double> g(Dim, 0.0);
    g[Dim - 1] = -9.81;
    return {p.regions, "cubicSpline", g, 0.0};
}

} // namespace marea::testing
