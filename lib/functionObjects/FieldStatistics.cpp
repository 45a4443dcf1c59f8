#include "functionObjects/FieldStatistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace marea {

template <int Dim>
FieldStatistics<Dim>::FieldStatistics(const FunctionObjectSettings& settings, const FunctionObjectCase& on)
    : TabulatedFunctionObject<Dim>(settings, {"region"}), selection_(settings.dict, on.regions)
{
    this->describe("region", selection_.describe());
    this->addColumn("mass", perDepth(Dim, "kg"));
    this->addColumn("kineticEnergy", perDepth(Dim, "J"));
    this->addColumn("maxSpeed", "m/s");
    this->addColumn("minRho", "kg/m^3");
    this->addColumn("maxRho", "kg/m^3");
    this->addColumn("minP", "Pa");
    this->addColumn("maxP", "Pa");
    this->addColumn("count", "-");
}

template <int Dim>
void FieldStatistics<Dim>::sample(const ParticleSet<Dim>& particles, std::vector<double>& values)
{
    constexpr double inf = std::numeric_limits<double>::infinity();
    double mass = 0.0, kinetic = 0.0, maxSpeed2 = 0.0;
    double minRho = inf, maxRho = -inf, minP = inf, maxP = -inf;
    long long count = 0;
    for (std::size_t i = particles.fluid().begin; i < particles.fluid().end; ++i) {
        if (!selection_.contains(particles, i)) continue;
        const double speed2 = particles.velocity[i].squaredNorm();
        mass += particles.mass[i];
        kinetic += 0.5 * particles.mass[i] * speed2;
        maxSpeed2 = std::max(maxSpeed2, speed2);
        minRho = std::min(minRho, particles.density[i]);
        maxRho = std::max(maxRho, particles.density[i]);
        minP = std::min(minP, particles.pressure[i]);
        maxP = std::max(maxP, particles.pressure[i]);
        ++count;
    }
    values = {mass, kinetic, maxSpeed2, minRho, maxRho, minP, maxP, static_cast<double>(count)};
}

template <int Dim>
std::vector<Reduction> FieldStatistics<Dim>::combines() const
{
    using enum Reduction;
    return {sum, sum, max, min, max, min, max, sum};
}

template <int Dim>
void FieldStatistics<Dim>::finalise(std::vector<double>& values) const
{
    values[2] = std::sqrt(values[2]);
    if (values[7] == 0.0) // bounds of nothing are NaN
        for (std::size_t c = 2; c < 7; ++c) values[c] = std::numeric_limits<double>::quiet_NaN();
}

template class FieldStatistics<2>;
template class FieldStatistics<3>;

} // namespace marea
