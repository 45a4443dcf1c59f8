#include "functionObjects/WallPenetration.hpp"

#include "functionObjects/ParticleSearch.hpp"
#include "sph/walls/WallSurfaceDistance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace marea {

namespace {

template <int Dim>
bool isLattice(const ParticleSet<Dim>& particles, std::size_t w)
{
    const auto r = static_cast<std::size_t>(particles.region[w]);
    return r < particles.regions.size() && particles.regions[r].placement == RegionPlacement::lattice;
}

// The distance from a point at offset o from a cube's centre to the cube (side dx), 0 inside.
template <int Dim>
double distanceToCube(const Vector<Dim>& o, double dx)
{
    return (o.cwiseAbs() - Vector<Dim>::Constant(0.5 * dx)).cwiseMax(0.0).norm();
}

} // namespace

template <int Dim>
WallPenetration<Dim>::WallPenetration(const FunctionObjectSettings& settings, const FunctionObjectCase& on)
    : TabulatedFunctionObject<Dim>(settings, {"region"}), walls_(settings.dict, on.regions)
{
    this->describe("region", walls_.describe());
    this->describe("depth", "behind the wall surface: lattice walls, the shortest way out of their cells along the "
                            "axes (outside, minus the distance to the nearest cell); surface walls, -(x - x_b) . n_b "
                            "of the nearest");
    this->addColumn("behindSurface", "-");
    this->addColumn("beyondFirstRow", "-");
    this->addColumn("maxDepth", "m");
    this->addColumn("deepestId", "-");
}

template <int Dim>
void WallPenetration<Dim>::sample(const ParticleSet<Dim>& particles, std::vector<double>& values)
{
    constexpr double none = std::numeric_limits<double>::quiet_NaN();
    constexpr double infinity = std::numeric_limits<double>::infinity();
    const double dx = particles.dx;
    // The cells a ray out of the walls may cross lie within the search radius.
    const double radius = 3.0 * dx;
    const double reach = radius - 0.5 * std::sqrt(static_cast<double>(Dim)) * dx;
    ParticleSearch<Dim> search;
    search.build(particles, radius);
    long long behind = 0, beyond = 0;
    double deepest = -infinity;
    std::int64_t deepestId = -1;
    std::vector<Vector<Dim>> cells; // the lattice walls' cells about x, as offsets x_b - x
    for (std::size_t i = particles.fluid().begin; i < particles.fluid().end; ++i) {
        cells.clear();
        double outside = infinity; // the distance to the nearest lattice cell
        double surfaceDepth = -infinity, nearestSurface = infinity;
        std::int64_t nearestId = -1;
        search.forEachNeighbour(particles.position[i], [&](std::size_t j, const Vector<Dim>& xij, double r) {
            if (!walls_.contains(particles, j)) return;
            if (isLattice(particles, j)) {
                cells.push_back(-xij);
                outside = std::min(outside, distanceToCube<Dim>(xij, dx));
            } else if (r < 2.0 * dx && particles.normal[j].squaredNorm() > 0.0 &&
                       (r < nearestSurface || (r == nearestSurface && particles.id[j] < nearestId))) {
                // Between equally near ones the lower id: the same for any order of the particles.
                nearestSurface = r;
                nearestId = particles.id[j];
                surfaceDepth = -xij.dot(particles.normal[j]);
            }
        });
        double depth = -infinity;
        bool lattice = false;
        if (!cells.empty() && outside <= 2.0 * dx) {
            lattice = true;
            depth = -outside;
            if (outside == 0.0) { // inside a cell: the shortest way out along the lattice's axes
                depth = reach;
                const auto axes = surfaceDistance::Axes<Dim>::Identity();
                for (int a = 0; a < Dim; ++a)
                    for (const double sign : {-1.0, 1.0}) {
                        const Vector<Dim> direction = sign * Vector<Dim>::Unit(a);
                        depth = std::min(depth, surfaceDistance::distanceAlong<Dim>(direction, cells, axes, dx, reach));
                    }
            }
        }
        if (surfaceDepth > depth) {
            depth = surfaceDepth;
            lattice = false;
        }
        if (depth == -infinity) continue; // no wall near
        const double firstRow = lattice ? 0.5 * dx : 0.0;
        if (depth > 0.0) ++behind;
        if (depth > firstRow + 0.5 * dx) ++beyond;
        if (depth > deepest || (depth == deepest && particles.id[i] < deepestId)) {
            deepest = depth;
            deepestId = particles.id[i];
        }
    }
    values = {static_cast<double>(behind), static_cast<double>(beyond), deepestId < 0 ? none : deepest,
              deepestId < 0 ? none : static_cast<double>(deepestId)};
}

template class WallPenetration<2>;
template class WallPenetration<3>;

} // namespace marea
