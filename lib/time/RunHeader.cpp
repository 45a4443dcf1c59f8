#include "time/RunHeader.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

namespace marea {

namespace {

const char* integratorName(IntegratorType t)
{
    switch (t) {
    case IntegratorType::predictorCorrector: return "predictor-corrector (Monaghan 1989)";
    case IntegratorType::symplectic: return "symplectic position Verlet";
    case IntegratorType::verlet: return "Verlet with a corrective step";
    }
    return "";
}

const char* viscosityName(ViscosityModel m)
{
    switch (m) {
    case ViscosityModel::none: return "none (Euler)";
    case ViscosityModel::morris: return "Morris laminar";
    case ViscosityModel::artificial: return "artificial (Monaghan)";
    case ViscosityModel::morrisArtificial: return "Morris laminar + artificial";
    }
    return "";
}

const char* wallName(WallModel w)
{
    switch (w) {
    case WallModel::virtualRepulsive: return "virtual particles + repulsive force";
    case WallModel::virtualOnly: return "virtual particles";
    case WallModel::repulsiveOnly: return "repulsive force";
    case WallModel::adami: return "generalised wall (Adami et al. 2012), no-slip";
    }
    return "";
}

} // namespace

// Gravity, and the largest speed it can give the fluid, sqrt(2 g H) with H the fluid's extent
// along g: weak compressibility wants c0 at least ten times that (Monaghan 1994).
template <int Dim> void printGravity(std::ostream& log, const CaseSetup& setup, const ParticleSet<Dim>& p)
{
    double g2 = 0.0;
    for (const double g : setup.gravity) g2 += g * g;
    const double g = std::sqrt(g2);
    const bool given = std::filesystem::exists(setup.caseDir / "constant" / "g");
    if (g == 0.0) {
        fmt::print(log, "Gravity     : none{}\n", given ? "" : " (no constant/g: the case has no gravity)");
        return;
    }
    double low = 0.0, high = 0.0;
    for (std::size_t i = 0; i < p.fluidCount; ++i) {
        double along = 0.0;
        for (int d = 0; d < Dim; ++d) along += p.position[i][d] * setup.gravity[static_cast<std::size_t>(d)] / g;
        low = i == 0 ? along : std::min(low, along);
        high = i == 0 ? along : std::max(high, along);
    }
    const double height = high - low;
    const double speed = std::sqrt(2.0 * g * height);
    fmt::print(log,
               "Gravity     : g = ({}) m/s^2; fluid height along g H = {:.6g} m, sqrt(2 g H) = {:.6g} m/s, "
               "c0 = {:.3g} sqrt(2 g H)\n",
               fmt::join(setup.gravity, " "), height, speed, speed > 0.0 ? setup.physics.c0 / speed : 0.0);
    if (setup.physics.c0 < 10.0 * speed)
        fmt::print(log,
                   "Warning     : c0 = {:.6g} m/s is below 10 sqrt(2 g H) = {:.6g} m/s: density may vary by more than "
                   "1%; raise c0 in constant/physicalProperties\n",
                   setup.physics.c0, 10.0 * speed);
}

template <int Dim>
void printRunHeader(std::ostream& log, const CaseSetup& setup, const ParticleSet<Dim>& particles,
                    const std::string& commandLine)
{
    const auto& p = particles;
    const auto& s = setup.schemes;
    if (!commandLine.empty()) fmt::print(log, "Exec        : {}\n", commandLine);
    fmt::print(log, "Case        : {}\n", std::filesystem::absolute(setup.caseDir).lexically_normal().string());
    fmt::print(log, "Threads     : {}\n", omp_get_max_threads());
    fmt::print(log, "Particles   : {} fluid, {} wall ({} in all), {}D\n", p.fluidCount, p.wallCount(), p.size(), Dim);
    fmt::print(log, "Spacing     : dx = {:.6g} m, h = {:.6g} m\n", p.dx, p.h);
    fmt::print(log, "Fluid       : rho0 = {:.6g} kg/m^3, c0 = {:.6g} m/s, nu = {:.6g} m^2/s, EOS {}\n",
               setup.physics.rho0, setup.physics.c0, setup.physics.nu,
               setup.physics.eos == EquationOfStateType::tait ? "Tait" : "linear (Morris)");
    printGravity(log, setup, p);
    fmt::print(log, "Formulation : kernel {}, {} density{}, viscosity {}, walls: {}{}\n", s.kernel,
               s.densityEquation == DensityEquation::summation ? "summation" : "continuity",
               s.densityFilter == DensityFilter::none
                   ? std::string()
                   : fmt::format(" + {} filter every {} steps",
                                 s.densityFilter == DensityFilter::mls ? "MLS" : "Shepard", s.filterEvery),
               viscosityName(s.viscosity), wallName(s.walls),
               s.xsphEpsilon > 0.0 ? fmt::format(", XSPH epsilon {}", s.xsphEpsilon) : "");
    if (s.diffusion != DiffusionModel::none)
        fmt::print(log, "Diffusion   : delta-SPH {}, delta {}\n",
                   s.diffusion == DiffusionModel::fourtakas ? "Fourtakas et al. 2019" : "Molteni & Colagrossi 2009",
                   s.diffusionDelta);
    if (s.transportBackgroundPressure > 0.0)
        fmt::print(log, "Transport   : transport velocity (Adami, Hu & Adams 2013), background pressure {:.6g} Pa\n",
                   s.transportBackgroundPressure);
    if (s.energy == EnergyModel::conduction)
        fmt::print(log, "Energy      : heat conduction (Cleary & Monaghan 1999), Cv {}, k {}, wall temperature {}\n",
                   *setup.physics.Cv, *setup.physics.k,
                   s.wallTemperature == WallTemperature::mirrored ? "mirrored about the wall surface" : "fixed");
    fmt::print(log, "Integrator  : {}, maxCo {}\n\n", integratorName(s.integrator), setup.control.maxCo);
}

template void printRunHeader<2>(std::ostream&, const CaseSetup&, const ParticleSet<2>&, const std::string&);
template void printRunHeader<3>(std::ostream&, const CaseSetup&, const ParticleSet<3>&, const std::string&);

} // namespace marea
