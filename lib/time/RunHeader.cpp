#include "time/RunHeader.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <omp.h>

#include <filesystem>
#include <string>

namespace marea {

template <int Dim>
void printRunHeader(std::ostream& log, const CaseSetup& setup, const ParticleSet<Dim>& particles,
                    const std::vector<std::pair<std::string, std::string>>& formulation)
{
    const auto& p = particles;
    fmt::print(log, "Case        : {}\n", std::filesystem::absolute(setup.caseDir).lexically_normal().string());
    fmt::print(log, "Threads     : {}\n", omp_get_max_threads());
    fmt::print(log, "Particles   : {} fluid, {} wall ({} in all), {}D\n", p.fluidCount, p.wallCount(), p.size(), Dim);
    fmt::print(log, "Spacing     : dx = {:.6g} m, h = {:.6g} m\n", p.dx, p.h);
    fmt::print(log, "Fluid       : rho0 = {:.6g} kg/m^3, c0 = {:.6g} m/s, nu = {:.6g} m^2/s, EOS {}\n",
               setup.physics.rho0, setup.physics.c0, setup.physics.nu,
               setup.physics.eos == EquationOfStateType::tait ? "Tait" : "linear (Morris)");
    for (const auto& [label, text] : formulation) fmt::print(log, "{:<12}: {}\n", label, text);
    fmt::print(log, "Time step   : maxCo {}\n\n", setup.control.maxCo);
}

using FormulationLines = std::vector<std::pair<std::string, std::string>>;
template void printRunHeader<2>(std::ostream&, const CaseSetup&, const ParticleSet<2>&, const FormulationLines&);
template void printRunHeader<3>(std::ostream&, const CaseSetup&, const ParticleSet<3>&, const FormulationLines&);

} // namespace marea
