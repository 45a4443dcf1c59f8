#include "time/RunHeader.hpp"
#include "core/InstructionSet.hpp"

#include <cstdlib>
#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

namespace marea {

// Gravity, and the largest speed it can give the fluid, sqrt(2 g H) with H the fluid's height
// along g: weak compressibility wants c0 at least ten times that (Monaghan 1994). Each particle
// stands for dx of the column, dx/2 either side of its centre, so H is the extent of the centres
// plus dx: a 0.3 m column of water reads 0.3 m.
template <int Dim>
void printGravity(std::ostream& log, const CaseSetup& setup, const ParticleSet<Dim>& p)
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
    const double height = high - low + p.dx;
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
                    const std::string& commandLine, const std::vector<std::pair<std::string, std::string>>& formulation,
                    bool followingFreeCores)
{
    const auto& p = particles;
    if (!commandLine.empty()) fmt::print(log, "Exec        : {}\n", commandLine);
    fmt::print(log, "Case        : {}\n", std::filesystem::absolute(setup.caseDir).lexically_normal().string());
    const char* spin = std::getenv("GOMP_SPINCOUNT");
    const char* policy = std::getenv("OMP_WAIT_POLICY");
    const int threads = omp_get_max_threads();
    fmt::print(
        log, "Threads     : {}{}{}\n", threads,
        followingFreeCores && threads > 1 ? ", fewer while other processes keep cores busy (-fixedThreads: never)" : "",
        policy ? fmt::format(", OMP_WAIT_POLICY={}", policy)
        : spin ? fmt::format(", waiting GOMP_SPINCOUNT={}", spin)
               : std::string());
    fmt::print(log, "Pair loop   : {}\n", describe(pairLoopInstructionSet()));
    fmt::print(log, "Particles   : {} fluid, {} wall ({} in all), {}D\n", p.fluidCount, p.wallCount(), p.size(), Dim);
    fmt::print(log, "Spacing     : dx = {:.6g} m, h = {:.6g} m\n", p.dx, p.h);
    fmt::print(log, "Fluid       : rho0 = {:.6g} kg/m^3, c0 = {:.6g} m/s, nu = {:.6g} m^2/s\n", setup.physics.rho0,
               setup.physics.c0, setup.physics.nu);
    printGravity(log, setup, p);
    if (const SchemeSettings& schemes = setup.schemes; !schemes.preset.empty())
        fmt::print(log, "Preset      : {} ({}){}\n", schemes.preset, schemes.presetFile.string(),
                   schemes.changed.empty() ? std::string(", as it is")
                                           : fmt::format(", the case changes {}", fmt::join(schemes.changed, ", ")));
    for (const auto& [label, text] : formulation) fmt::print(log, "{:<12}: {}\n", label, text);
    if (setup.motion)
        for (const RegionMotion& m : setup.motion->regions)
            fmt::print(log, "Motion      : {} ({}), {}\n", m.region, setup.motion->file, m.description);
    for (const DampingZone& z : setup.damping)
        fmt::print(log, "Damping     : {} (constant/dampingZones), from ({}) to ({}), rate {:.6g} 1/s\n", z.name,
                   fmt::join(z.start, " "), fmt::join(z.end, " "), z.rate);
    fmt::print(log, "Time step   : maxCo {}\n\n", setup.control.maxCo);
}

using FormulationLines = std::vector<std::pair<std::string, std::string>>;
template void printRunHeader<2>(std::ostream&, const CaseSetup&, const ParticleSet<2>&, const std::string&,
                                const FormulationLines&, bool);
template void printRunHeader<3>(std::ostream&, const CaseSetup&, const ParticleSet<3>&, const std::string&,
                                const FormulationLines&, bool);

} // namespace marea
