#include "functionObjects/WallPenetration.hpp"

#include "functionObjects/KernelChoice.hpp"
#include "functionObjects/ParticleSearch.hpp"
#include "sph/walls/WallSurfaceDistance.hpp"

#include <cmath>
#include <limits>
#include <variant>

namespace marea {

namespace {

template <int Dim>
bool isLattice(const ParticleSet<Dim>& particles, std::size_t w)
{
    const auto r = static_cast<std::size_t>(particles.region[w]);
    return r < particles.regions.size() && particles.regions[r].placement == RegionPlacement::lattice;
}

} // namespace

template <int Dim>
WallPenetration<Dim>::WallPenetration(const FunctionObjectSettings& settings, const FunctionObjectCase& on)
    : TabulatedFunctionObject<Dim>(settings, {"region"}), walls_(settings.dict, on.regions),
      kernel_(knownKernel(typeName, on.kernel))
{
    this->describe("region", walls_.describe());
    this->describe("depth", "behind the wall surface, from the nearest wall particle within 2 dx: d_b - (x - x_b) . "
                            "n_b (d_b: lattice rows (k - 1/2) dx, surface walls 0)");
    this->addColumn("behindSurface", "-");
    this->addColumn("beyondFirstRow", "-");
    this->addColumn("maxDepth", "m");
    this->addColumn("deepestId", "-");
}

template <int Dim>
double WallPenetration<Dim>::surfaceDistanceOf(const ParticleSet<Dim>& particles, std::size_t w)
{
    if (!isLattice(particles, w)) return 0.0;
    auto found = surfaceDistance_.find(particles.id[w]);
    if (found != surfaceDistance_.end()) return found->second;
    // The kernel's radius, as mDBC measures them.
    const double radius =
        std::visit([](const auto& kernel) { return kernel.radius(); }, makeKernel<Dim>(kernel_, particles.h));
    const std::vector<double> measured = WallSurfaceDistances::measured(particles, radius);
    surfaceDistance_.clear();
    for (std::size_t j = particles.walls().begin; j < particles.walls().end; ++j)
        surfaceDistance_[particles.id[j]] = measured[j - particles.walls().begin];
    return surfaceDistance_.at(particles.id[w]);
}

template <int Dim>
void WallPenetration<Dim>::sample(const ParticleSet<Dim>& particles, std::vector<double>& values)
{
    constexpr double none = std::numeric_limits<double>::quiet_NaN();
    const double dx = particles.dx;
    ParticleSearch<Dim> search;
    search.build(particles, 2.0 * dx);
    long long behind = 0, beyond = 0;
    double deepest = -std::numeric_limits<double>::infinity();
    std::int64_t deepestId = -1;
    for (std::size_t i = particles.fluid().begin; i < particles.fluid().end; ++i) {
        std::size_t nearest = particles.size();
        double nearestR = std::numeric_limits<double>::infinity();
        search.forEachNeighbour(particles.position[i], [&](std::size_t j, const Vector<Dim>&, double r) {
            // The lower id between equally near ones: the same answer for any particle order.
            if (!walls_.contains(particles, j)) return;
            if (r < nearestR || (r == nearestR && particles.id[j] < particles.id[nearest])) {
                nearest = j;
                nearestR = r;
            }
        });
        if (nearest == particles.size()) continue;
        const Vector<Dim>& n = particles.normal[nearest];
        if (n.squaredNorm() == 0.0) continue; // a wall particle without a surface
        const double surface = surfaceDistanceOf(particles, nearest);
        const double depth = surface - (particles.position[i] - particles.position[nearest]).dot(n);
        const double firstRow = isLattice(particles, nearest) ? 0.5 * dx : 0.0;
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
