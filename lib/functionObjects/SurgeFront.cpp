#include "functionObjects/SurgeFront.hpp"

#include <fmt/format.h>

#include <limits>

namespace marea {

template <int Dim>
SurgeFront<Dim>::SurgeFront(const FunctionObjectSettings& settings, const FunctionObjectCase& on)
    : TabulatedFunctionObject<Dim>(settings, {"direction", "origin", "region", "maxHeight"}),
      direction_(Vector<Dim>::Unit(0)), origin_(Vector<Dim>::Zero()), selection_(settings.dict, on.regions)
{
    const Dictionary& dict = settings.dict;
    if (dict.has("direction")) {
        direction_ = dict.getVector<Dim>("direction");
        if (direction_.norm() == 0.0)
            dict.fail("direction", "the direction must not be the zero vector",
                      Dim == 2 ? "for a front running along +x write (1 0)"
                               : "for a front running along +x write (1 0 0)");
        direction_.normalize();
    }
    if (dict.has("origin")) origin_ = dict.getVector<Dim>("origin");
    if (dict.has("maxHeight")) maxHeight_ = dict.getNumber("maxHeight");

    this->describe("direction", formatVector<Dim>(direction_));
    this->describe("origin", formatVector<Dim>(origin_));
    this->describe("region", selection_.describe());
    this->describe("maxHeight", maxHeight_
                                    ? fmt::format("{:g} m above origin along {}", *maxHeight_, Dim == 2 ? "y" : "z")
                                    : std::string("none"));
    this->addColumn("front", "m");
}

template <int Dim>
void SurgeFront<Dim>::sample(const ParticleSet<Dim>& particles, std::vector<double>& values)
{
    double front = -std::numeric_limits<double>::infinity();
    for (std::size_t i = particles.fluid().begin; i < particles.fluid().end; ++i) {
        if (!selection_.contains(particles, i)) continue;
        const Vector<Dim> r = particles.position[i] - origin_;
        if (maxHeight_ && !(r[Dim - 1] < *maxHeight_)) continue;
        front = std::max(front, r.dot(direction_));
    }
    values[0] = front;
}

template <int Dim>
void SurgeFront<Dim>::finalise(std::vector<double>& values) const
{
    if (values[0] == -std::numeric_limits<double>::infinity()) values[0] = std::numeric_limits<double>::quiet_NaN();
}

template class SurgeFront<2>;
template class SurgeFront<3>;

} // namespace marea
