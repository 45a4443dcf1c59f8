#include "functionObjects/SteadyState.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace marea {

template <int Dim>
SteadyState<Dim>::SteadyState(const FunctionObjectSettings& settings, const FunctionObjectCase& on)
    : TabulatedFunctionObject<Dim>(settings, {"region", "window", "timeScale", "tolerance"}),
      selection_(settings.dict, on.regions), window_(settings.dict.getNumber("window", Range::positive())),
      timeScale_(settings.dict.getNumber("timeScale", window_, Range::positive())),
      tolerance_(settings.dict.getNumber("tolerance", Range::positive())), change_(window_, timeScale_)
{
    if (this->writeInterval() > 0.25 * window_)
        settings.dict.fail("writeInterval",
                           fmt::format("a sample every {:g} s gives fewer than 4 per window of {:g} s, too few "
                                       "for its mean",
                                       this->writeInterval(), window_),
                           "give a writeInterval of at most a quarter of the window, or 0 for every time step");
    this->describe("region", selection_.describe());
    this->describe("window", fmt::format("{:g} s", window_));
    this->describe("timeScale", fmt::format("{:g} s", timeScale_));
    this->describe("tolerance", fmt::format("{:g}", tolerance_));
    this->addColumn("kineticEnergy", perDepth(Dim, "J"));
    this->addColumn("windowMean", perDepth(Dim, "J"));
    this->addColumn("relativeChange", "-");
}

template <int Dim>
void SteadyState<Dim>::sample(const ParticleSet<Dim>& particles, std::vector<double>& values)
{
    double kinetic = 0.0;
    for (std::size_t i = particles.fluid().begin; i < particles.fluid().end; ++i)
        if (selection_.contains(particles, i)) kinetic += 0.5 * particles.mass[i] * particles.velocity[i].squaredNorm();
    values = {kinetic, 0.0, 0.0}; // the last two follow() the combined energy
}

template <int Dim>
std::vector<Reduction> SteadyState<Dim>::combines() const
{
    using enum Reduction;
    return {sum, sum, sum};
}

template <int Dim>
void SteadyState<Dim>::follow(double time, std::vector<double>& values)
{
    constexpr double none = std::numeric_limits<double>::quiet_NaN();
    change_.add(time, values[0]);
    const std::optional<double> mean = change_.lastMean();
    const std::optional<double> change = change_.relativeChange();
    values[1] = mean.value_or(none);
    values[2] = change.value_or(none);
    if (change && !stopRequest_ && std::abs(*change) < tolerance_)
        stopRequest_ = fmt::format("steadyState '{}': the kinetic energy's mean changed by {:.3g} of itself per "
                                   "{:g} s between the last two windows of {:g} s (tolerance {:g})",
                                   this->name(), *change, timeScale_, window_, tolerance_);
}

template class SteadyState<2>;
template class SteadyState<3>;

} // namespace marea
