#include "functionObjects/ColumnHeight.hpp"

#include <fmt/format.h>

#include <limits>

namespace marea {

template <int Dim>
ColumnHeight<Dim>::ColumnHeight(const FunctionObjectSettings& settings, const FunctionObjectCase& on)
    : TabulatedFunctionObject<Dim>(settings, {"axis", "band", "region"}), axis_(Vector<Dim>::Unit(Dim - 1)),
      bandMin_(Vector<Dim>::Constant(-std::numeric_limits<double>::infinity())),
      bandMax_(Vector<Dim>::Constant(std::numeric_limits<double>::infinity())), selection_(settings.dict, on.regions)
{
    const Dictionary& dict = settings.dict;
    if (dict.has("axis")) {
        axis_ = dict.getVector<Dim>("axis");
        if (axis_.norm() == 0.0)
            dict.fail("axis", "the axis must not be the zero vector",
                      Dim == 2 ? "for the height along y write (0 1)" : "for the height along z write (0 0 1)");
        axis_.normalize();
    }
    if (dict.has("band")) {
        const Dictionary band = dict.subDict("band");
        band.allowOnly({"min", "max"});
        const char* example =
            Dim == 2 ? "band: { min: (0 0), max: (0.1 10) }" : "band: { min: (0 0 0), max: (0.1 1 10) }";
        if (!band.has("min") && !band.has("max")) dict.fail("band", "the band needs min, max or both", example);
        if (band.has("min")) bandMin_ = band.getVector<Dim>("min");
        if (band.has("max")) bandMax_ = band.getVector<Dim>("max");
        if ((bandMin_.array() > bandMax_.array()).any())
            band.fail("max", "every component of max must be at least that of min", example);
    }

    this->describe("axis", formatVector<Dim>(axis_));
    this->describe("band", fmt::format("min {} max {}", formatVector<Dim>(bandMin_), formatVector<Dim>(bandMax_)));
    this->describe("region", selection_.describe());
    this->addColumn("height", "m");
}

template <int Dim>
void ColumnHeight<Dim>::sample(const ParticleSet<Dim>& particles, std::vector<double>& values)
{
    double height = -std::numeric_limits<double>::infinity();
    for (std::size_t i = particles.fluid().begin; i < particles.fluid().end; ++i) {
        if (!selection_.contains(particles, i)) continue;
        const Vector<Dim>& x = particles.position[i];
        if ((x.array() < bandMin_.array()).any() || (x.array() > bandMax_.array()).any()) continue;
        height = std::max(height, x.dot(axis_));
    }
    values[0] = height;
}

template <int Dim>
void ColumnHeight<Dim>::finalise(std::vector<double>& values) const
{
    if (values[0] == -std::numeric_limits<double>::infinity()) values[0] = std::numeric_limits<double>::quiet_NaN();
}

template class ColumnHeight<2>;
template class ColumnHeight<3>;

} // namespace marea
