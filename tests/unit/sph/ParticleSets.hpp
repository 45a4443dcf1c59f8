#pragma once
// Particle sets the pair-loop tests start from: a square lattice, a random cloud, a jittered
// lattice, wall layers beside it, and a strip of fluid over a flat lattice wall.
#include "neighbours/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "sph/EquationOfState.hpp"

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>

namespace marea::particleSets {

// A particle of water at rest (rho0 = 1000, zero pressure) at (x, y), of mass 1000 dx^2.
inline void addWater(ParticleSet<2>& p, double x, double y, double dx, const Vector<2>& velocity)
{
    p.position.emplace_back(x, y);
    p.velocity.push_back(velocity);
    p.normal.push_back(Vector<2>::Zero());
    p.mass.push_back(1000.0 * dx * dx);
    p.density.push_back(1000.0);
    p.pressure.push_back(0.0);
    p.id.push_back(static_cast<std::int64_t>(p.id.size()));
    p.region.push_back(0);
}

// A square lattice of nx x ny particles of spacing dx, cell centres from the origin, at
// rho0 = 1000 and zero pressure.
inline ParticleSet<2> lattice(int nx, int ny, double dx, const Vector<2>& velocity)
{
    ParticleSet<2> p;
    for (int a = 0; a < nx; ++a)
        for (int b = 0; b < ny; ++b) addWater(p, (a + 0.5) * dx, (b + 0.5) * dx, dx, velocity);
    p.fluidCount = p.size();
    p.dx = dx;
    p.h = 1.333 * dx;
    return p;
}

// n fluid particles at random in a cube of n dx^Dim, with random velocities, masses within
// 10% and densities within 2% of water's, and the Tait pressure of their density.
template <int Dim>
ParticleSet<Dim> randomFluid(std::size_t n, double dx, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    ParticleSet<Dim> p;
    const double side = std::pow(static_cast<double>(n), 1.0 / Dim) * dx;
    const TaitEquation eos{1000.0, 20.0, 7.0, 0.0};
    for (std::size_t i = 0; i < n; ++i) {
        Vector<Dim> x, v;
        for (int d = 0; d < Dim; ++d) {
            x[d] = side * unit(rng);
            v[d] = unit(rng) - 0.5;
        }
        p.position.push_back(x);
        p.velocity.push_back(v);
        p.normal.push_back(Vector<Dim>::Zero());
        p.mass.push_back(1000.0 * std::pow(dx, Dim) * (0.9 + 0.2 * unit(rng)));
        p.density.push_back(1000.0 * (0.98 + 0.04 * unit(rng)));
        p.pressure.push_back(eos.pressure(p.density.back()));
        p.id.push_back(static_cast<std::int64_t>(i));
        p.region.push_back(0);
    }
    p.fluidCount = n;
    p.dx = dx;
    p.h = 1.333 * dx;
    return p;
}

// A cube of n^Dim fluid particles on a lattice of spacing dx (sites at (k + 0.5) dx), each
// coordinate moved by up to `jitter` dx, with random velocities in [-0.5, 0.5) m/s, masses
// within 10% and densities within 2% of water's, and the Tait pressure of their density
// (negative below rho0).
template <int Dim>
ParticleSet<Dim> jitteredLattice(int n, double dx, double jitter, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const TaitEquation eos{1000.0, 20.0, 7.0, 0.0};
    ParticleSet<Dim> p;
    int sites = 1;
    for (int d = 0; d < Dim; ++d) sites *= n;
    for (int k = 0; k < sites; ++k) {
        Vector<Dim> x, v;
        for (int d = 0, rest = k; d < Dim; ++d, rest /= n) {
            x[d] = (rest % n + 0.5 + jitter * (2.0 * unit(rng) - 1.0)) * dx;
            v[d] = unit(rng) - 0.5;
        }
        p.position.push_back(x);
        p.velocity.push_back(v);
        p.normal.push_back(Vector<Dim>::Zero());
        p.mass.push_back(1000.0 * std::pow(dx, Dim) * (0.9 + 0.2 * unit(rng)));
        p.density.push_back(1000.0 * (0.98 + 0.04 * unit(rng)));
        p.pressure.push_back(eos.pressure(p.density.back()));
        p.id.push_back(static_cast<std::int64_t>(p.id.size()));
        p.region.push_back(0);
    }
    p.fluidCount = p.size();
    p.dx = dx;
    p.h = 1.333 * dx;
    return p;
}

// Appends wall particles to a jitteredLattice(n, dx, ...) cube: `layers` rows at the wall
// spacing dx/2 below its first face along axis 0 and along the last axis (x < 0 and, in 2D,
// y < 0), normals into the fluid, with random velocities in [-0.5, 0.5) m/s and densities
// within 2% of water's at their Tait pressure, as virtual walls moving and pressed.
template <int Dim>
void addWallLayers(ParticleSet<Dim>& p, int n, int layers, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const TaitEquation eos{1000.0, 20.0, 7.0, 0.0};
    const double dp = 0.5 * p.dx;
    const int m = 2 * n; // wall sites along each axis of a face
    int faceSites = 1;
    for (int d = 1; d < Dim; ++d) faceSites *= m;
    for (const int axis : {0, Dim - 1})
        for (int layer = 0; layer < layers; ++layer)
            for (int k = 0; k < faceSites; ++k) {
                Vector<Dim> x, v, normal = Vector<Dim>::Zero();
                normal[axis] = 1.0;
                x[axis] = -(layer + 0.5) * dp;
                for (int d = 0, rest = k; d < Dim; ++d) {
                    v[d] = unit(rng) - 0.5;
                    if (d == axis) continue;
                    x[d] = (rest % m + 0.5) * dp;
                    rest /= m;
                }
                p.position.push_back(x);
                p.velocity.push_back(v);
                p.normal.push_back(normal);
                p.mass.push_back(1000.0 * std::pow(dp, Dim));
                p.density.push_back(1000.0 * (0.98 + 0.04 * unit(rng)));
                p.pressure.push_back(eos.pressure(p.density.back()));
                p.id.push_back(static_cast<std::int64_t>(p.id.size()));
                p.region.push_back(1);
            }
}

// The index of the particle nearest to point (the first of equals).
template <int Dim>
std::size_t nearest(const ParticleSet<Dim>& p, const Vector<Dim>& point)
{
    std::size_t best = 0;
    for (std::size_t i = 1; i < p.size(); ++i)
        if ((p.position[i] - point).norm() < (p.position[best] - point).norm()) best = i;
    return best;
}

// A strip of fluid over a flat lattice wall, periodic along x so that every column is alike:
// columns x fluidRows fluid particles at ((a + 1/2) dx, (b + 1/2) dx) above the wall surface
// y = 0, then wallRows wall rows at y = -(k - 1/2) dx, as genParticles places them, normals
// (0 1); column by column, the fluid's from the wall up, the walls' from the wall down. Water
// at rest: density 1000, mass 1000 dx^2, no velocity, no pressure; h = 1.333 dx.
struct WallStrip {
    double dx = 0.01;
    int columns = 16;
    int fluidRows = 8;
    int wallRows = 3;

    ParticleSet<2> particles() const
    {
        ParticleSet<2> p = lattice(columns, fluidRows, dx, Vector<2>::Zero());
        for (int a = 0; a < columns; ++a)
            for (int k = 1; k <= wallRows; ++k) {
                addWater(p, (a + 0.5) * dx, -(k - 0.5) * dx, dx, Vector<2>::Zero());
                p.normal.back() = Vector<2>(0.0, 1.0);
            }
        return p;
    }

    // The neighbour search of the strip's particles, radius 2h.
    CellList<2> cells(const ParticleSet<2>& p) const
    {
        CellList<2> list(Vector<2>(0.0, -wallRows * dx), Vector<2>(columns * dx, fluidRows * dx), 2 * p.h,
                         {true, false});
        if (list.build(p.position)) throw std::logic_error("WallStrip: a particle outside its own grid");
        return list;
    }
};

} // namespace marea::particleSets
