#pragma once
// fieldStatistics: the sanity numbers every run wants, over the selected fluid: total mass,
// kinetic energy 0.5 sum m |v|^2, largest speed, density and pressure bounds, particle
// count. Keys: region (one fluid region; default all).
#include "functionObjects/FluidSelection.hpp"
#include "functionObjects/TabulatedFunctionObject.hpp"

namespace marea {

template <int Dim>
class FieldStatistics : public TabulatedFunctionObject<Dim> {
public:
    static constexpr const char* typeName = "fieldStatistics";

    FieldStatistics(const FunctionObjectSettings& settings, const FunctionObjectCase& on);

private:
    void sample(const ParticleSet<Dim>& particles, std::vector<double>& values) override;
    std::vector<Reduction> combines() const override;
    void finalise(std::vector<double>& values) const override;

    FluidSelection selection_;
};

} // namespace marea
