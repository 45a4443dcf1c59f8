#include "time/RunHeader.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <omp.h>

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

template <int Dim> void printRunHeader(std::ostream& log, const CaseSetup& setup, const ParticleSet<Dim>& particles)
{
    const auto& p = particles;
    const auto& s = setup.schemes;
    fmt::print(log, "Case        : {}\n", std::filesystem::absolute(setup.caseDir).lexically_normal().string());
    fmt::print(log, "Threads     : {}\n", omp_get_max_threads());
    fmt::print(log, "Particles   : {} fluid, {} wall ({} in all), {}D\n", p.fluidCount, p.wallCount(), p.size(), Dim);
    fmt::print(log, "Spacing     : dx = {:.6g} m, h = {:.6g} m\n", p.dx, p.h);
    fmt::print(log, "Fluid       : rho0 = {:.6g} kg/m^3, c0 = {:.6g} m/s, nu = {:.6g} m^2/s, EOS {}\n",
               setup.physics.rho0, setup.physics.c0, setup.physics.nu,
               setup.physics.eos == EquationOfStateType::tait ? "Tait" : "linear (Morris)");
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

template void printRunHeader<2>(std::ostream&, const CaseSetup&, const ParticleSet<2>&);
template void printRunHeader<3>(std::ostream&, const CaseSetup&, const ParticleSet<3>&);

} // namespace marea
