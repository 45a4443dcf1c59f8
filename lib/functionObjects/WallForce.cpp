#include "functionObjects/WallForce.hpp"

#include "functionObjects/KernelChoice.hpp"
#include "functionObjects/WallSelection.hpp"
#include "functionObjects/WallSurface.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <Eigen/Geometry> // cross

#include <algorithm>
#include <variant>

namespace marea {

namespace {

// x as a point of 3-D space, for the moments' cross products (z = 0 in 2-D).
template <int Dim>
Vector<3> in3d(const Vector<Dim>& x)
{
    Vector<3> out = Vector<3>::Zero();
    for (int d = 0; d < Dim; ++d) out[d] = x[d];
    return out;
}

// The velocity the solver's viscous terms see of wall particle w (sph/walls/GeneralisedWalls.hpp):
// its own, or the mirror of the fluid's kernel-weighted velocity around it.
template <int Dim, class Kernel>
Vector<Dim> viscousWallVelocity(std::size_t w, WallViscousVelocity mode, const ParticleSet<Dim>& particles,
                                const ParticleSearch<Dim>& search, const Kernel& kernel)
{
    const Vector<Dim>& own = particles.velocity[w];
    if (mode == WallViscousVelocity::own) return own;
    double weight = 0.0;
    Vector<Dim> sum = Vector<Dim>::Zero();
    search.forEachNeighbour(particles.position[w], [&](std::size_t f, const Vector<Dim>&, double r) {
        if (!particles.isFluid(f) || r >= kernel.radius()) return;
        const double W = kernel.value(r);
        weight += W;
        sum += W * particles.velocity[f];
    });
    if (!(weight > 0.0)) return own;
    const Vector<Dim> fluid = sum / weight;
    if (mode == WallViscousVelocity::noSlipMirror) return 2.0 * own - fluid;
    const Vector<Dim>& n = particles.normal[w];
    return fluid - 2.0 * (fluid - own).dot(n) * n;
}

} // namespace

template <int Dim>
WallForce<Dim>::WallForce(const FunctionObjectSettings& settings, const FunctionObjectCase& on)
    : TabulatedFunctionObject<Dim>(settings, ShepardPressure<Dim>::withKeys({"region", "CofR"})), dict_(settings.dict),
      kernel_(knownKernel(typeName, on.kernel)),
      region_(
          WallSelection(settings.dict, on.regions, "wallForce needs the wall region whose load it measures").index()),
      regionName_(on.regions[static_cast<std::size_t>(region_)].name), pressure_(settings.dict, on),
      mu_(on.rho0 * on.nu), wallVelocity_(on.wallVelocity)
{
    if (settings.dict.has("CofR")) centreOfRotation_ = settings.dict.getVector<Dim>("CofR");
    this->describe("region", regionName_);
    this->describe("placement", placementName(on.regions[static_cast<std::size_t>(region_)].placement));
    for (const auto& [key, value] : pressure_.describe()) this->describe(key, value);
    this->describe("kernel", kernel_);
    this->describe("force", "of the fluid on the wall: pressure, sum of p A n over its surface (n into the wall), "
                            "plus viscous, minus the laminar force on the fluid from the wall particles");
    static const char* wallVelocityNames[] = {"the wall particles' own", "no-slip mirror of the fluid's",
                                              "slip mirror of the fluid's"};
    this->describe("viscous", mu_ > 0.0 ? fmt::format("mu = rho0 nu = {:g} Pa s, wall velocity {}", mu_,
                                                      wallVelocityNames[static_cast<int>(wallVelocity_)])
                                        : std::string("none (no nu in constant/physicalProperties)"));
    if (centreOfRotation_) this->describe("CofR", formatVector<Dim>(*centreOfRotation_));
    const char* axes[] = {"x", "y", "z"};
    for (const char* part : {"F", "Fp", "Fv"})
        for (int d = 0; d < Dim; ++d) this->addColumn(fmt::format("{}{}", part, axes[d]), perDepth(Dim, "N"));
    if (!centreOfRotation_) return;
    for (const char* part : {"M", "Mp", "Mv"})
        for (int d = Dim == 2 ? 2 : 0; d < 3; ++d)
            this->addColumn(fmt::format("{}{}", part, axes[d]), perDepth(Dim, "N m"));
}

template <int Dim>
void WallForce<Dim>::sample(const ParticleSet<Dim>& particles, std::vector<double>& values)
{
    if (!(particles.h > 0.0) || !(particles.dx > 0.0)) return;
    std::visit(
        [&](const auto& kernel) {
            search_.build(particles, std::max(kernel.radius(), particles.dx));
            const WallSurface<Dim> surface = wallSurface(particles, region_, search_);
            if (!surface.refusal.empty())
                dict_.fail(
                    "region",
                    fmt::format("wallForce cannot integrate the surface of '{}': {}", regionName_, surface.refusal),
                    "wallForce integrates walls placed on the lattice of a box region (placement: lattice) "
                    "and, in 2-D, one row of surface walls (placement: surface, layers: 0)");
            const Vector<Dim> centre = centreOfRotation_.value_or(Vector<Dim>::Zero());
            Vector<Dim> pressureForce = Vector<Dim>::Zero(), viscousForce = Vector<Dim>::Zero();
            Vector<3> pressureMoment = Vector<3>::Zero(), viscousMoment = Vector<3>::Zero();
            for (const auto& element : surface.elements) {
                const Vector<Dim> f = pressure_.at(element.point, particles, search_, kernel) * element.area;
                pressureForce += f;
                pressureMoment += in3d<Dim>(element.point - centre).cross(in3d<Dim>(f));
            }
            if (mu_ > 0.0) {
                const double eta2 = 0.01 * particles.h * particles.h;
                for (std::size_t j = particles.walls().begin; j < particles.walls().end; ++j) {
                    if (particles.region[j] != region_) continue;
                    const Vector<Dim> vj = viscousWallVelocity(j, wallVelocity_, particles, search_, kernel);
                    Vector<Dim> f = Vector<Dim>::Zero();
                    search_.forEachNeighbour(particles.position[j], [&](std::size_t i, const Vector<Dim>&, double r) {
                        if (!particles.isFluid(i) || !(r > 0.0) || r >= kernel.radius()) return;
                        const double rDotGrad = r * kernel.derivative(r);
                        f -= particles.mass[i] * particles.mass[j] * 2.0 * mu_ /
                             (particles.density[i] * particles.density[j]) * rDotGrad / (r * r + eta2) *
                             (particles.velocity[i] - vj);
                    });
                    viscousForce += f;
                    viscousMoment += in3d<Dim>(particles.position[j] - centre).cross(in3d<Dim>(f));
                }
            }
            std::size_t column = 0;
            for (const Vector<Dim>& force : {Vector<Dim>(pressureForce + viscousForce), pressureForce, viscousForce})
                for (int d = 0; d < Dim; ++d) values[column++] = force[d];
            if (!centreOfRotation_) return;
            for (const Vector<3>& moment : {Vector<3>(pressureMoment + viscousMoment), pressureMoment, viscousMoment})
                for (int d = Dim == 2 ? 2 : 0; d < 3; ++d) values[column++] = moment[d];
        },
        makeKernel<Dim>(kernel_, particles.h));
}

template class WallForce<2>;
template class WallForce<3>;

} // namespace marea
